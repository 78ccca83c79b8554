# The libFuzzer harnesses in the suite (label `fuzz`): fuzz.build builds them once per suite run with
# clang in <build>/fuzz (a project of its own, standalone/CMakeLists.txt; ccache makes rebuilds quick),
# then each harness runs 10 s on its committed corpus. scripts/fuzz.sh does the same outside CTest.
set(fuzz_harnesses topology frame layout design client_message server_message http_target)
set(fuzz_script "${PROJECT_SOURCE_DIR}/scripts/fuzz.sh")
set(fuzz_dir "${CMAKE_BINARY_DIR}/fuzz")
find_program(SYNOPSET_FUZZ_CXX NAMES clang++-14 clang++)
if(NOT SYNOPSET_FUZZ_CXX)
  add_test(NAME fuzz.clang_missing COMMAND ${CMAKE_COMMAND} -E echo
           "SKIPPED: clang++ not found (SYNOPSET_TEST_DEPS=1 scripts/setup.sh installs clang-14 and libFuzzer)")
  set_tests_properties(fuzz.clang_missing PROPERTIES LABELS fuzz SKIP_REGULAR_EXPRESSION "SKIPPED: ")
  return()
endif()
add_test(NAME fuzz.build COMMAND bash "${fuzz_script}" --build-only --build-dir "${fuzz_dir}")
set_tests_properties(fuzz.build PROPERTIES FIXTURES_SETUP fuzz_build LABELS fuzz TIMEOUT 1200)
foreach(h IN LISTS fuzz_harnesses)
  add_test(NAME fuzz.${h} COMMAND bash "${fuzz_script}" 10 --no-build --build-dir "${fuzz_dir}" --harness ${h})
  set_tests_properties(fuzz.${h} PROPERTIES FIXTURES_REQUIRED fuzz_build LABELS fuzz TIMEOUT 120)
endforeach()
