# The Python client (clients/python) against a real `synopset serve`. Debian's python3 (/usr/bin) is the
# one apt's setuptools, pytest and pandas belong to (scripts/setup.sh); another python3 first on PATH
# (pyenv) would not see them. Skipped (77) when venv or pytest is missing. The image call renders: `gl`.
find_program(SYNOPSET_DEBIAN_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SYNOPSET_DEBIAN_PYTHON3)
  set(SYNOPSET_DEBIAN_PYTHON3 python3)
endif()
add_test(NAME python.client
         COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/python_client.sh" "${SYNOPSET_DEBIAN_PYTHON3}"
                 "$<TARGET_FILE:synopset>" "${PROJECT_SOURCE_DIR}" "${CMAKE_CURRENT_BINARY_DIR}/python-client")
set_tests_properties(python.client PROPERTIES LABELS "python;gl" TIMEOUT 300 ${SYNOPSET_SKIP_PROPERTIES})
