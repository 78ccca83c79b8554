# Web client tests (issue 8): protocol.js against protocol/fixtures with node's test runner, and end to
# end in headless Chromium (Debian's /usr/bin/chromium driven by playwright-core) against a real
# `synopset serve` on a free port. Node modules are installed by the web.npm_ci fixture from the
# committed package-lock.json into tests/web/node_modules (git-ignored).
find_program(SYNOPSET_NODE node)
find_program(SYNOPSET_NPM npm)
if(NOT SYNOPSET_NODE OR NOT SYNOPSET_NPM)
  add_test(NAME web.node_missing COMMAND ${CMAKE_COMMAND} -E echo "node/npm not found: install them (scripts/setup.sh)")
  set_tests_properties(web.node_missing PROPERTIES WILL_FAIL ON)
  return()
endif()
set(web_dir "${CMAKE_CURRENT_SOURCE_DIR}")

add_test(NAME web.protocol COMMAND ${SYNOPSET_NODE} --test "${web_dir}/protocol.test.mjs")
add_test(NAME web.client_units COMMAND ${SYNOPSET_NODE} --test "${web_dir}/client_units.test.mjs")

# node_modules from the committed lock file (npm ci), shared by the browser tests below.
add_test(NAME web.npm_ci COMMAND ${SYNOPSET_NPM} ci --no-audit --no-fund --loglevel=error WORKING_DIRECTORY "${web_dir}")
set_tests_properties(web.npm_ci PROPERTIES FIXTURES_SETUP web_node_modules TIMEOUT 600)

# Screenshots of every step are kept under build/test-artifacts/web/{real,mock}/.
# End to end against the real server (build/synopset serve) on a free port, small real dataset.
add_test(NAME web.e2e COMMAND ${SYNOPSET_NODE} --test "${web_dir}/e2e.test.mjs" WORKING_DIRECTORY "${web_dir}")
set_tests_properties(web.e2e PROPERTIES
  FIXTURES_REQUIRED web_node_modules RESOURCE_LOCK chromium TIMEOUT 600
  ENVIRONMENT "SYNOPSET_BINARY=$<TARGET_FILE:synopset>;SYNOPSET_DATASET=${SYNOPSET_TRIMMED_RUNS}/duplex20-melt;SYNOPSET_E2E_OUT=${CMAKE_BINARY_DIR}/test-artifacts/web/real")

# The same browser tests against the node stand-in server (tests/web/mock-server.mjs): client
# behaviour independent of the server's state.
add_test(NAME web.e2e_mock COMMAND ${SYNOPSET_NODE} --test "${web_dir}/e2e.test.mjs" WORKING_DIRECTORY "${web_dir}")
set_tests_properties(web.e2e_mock PROPERTIES
  FIXTURES_REQUIRED web_node_modules RESOURCE_LOCK chromium TIMEOUT 300 ENVIRONMENT "SYNOPSET_E2E_MOCK=1;SYNOPSET_E2E_OUT=${CMAKE_BINARY_DIR}/test-artifacts/web/mock")

# The comparison page (?compare=A,B) against a real server of two runs of the same duplex.
add_test(NAME web.e2e_compare COMMAND ${SYNOPSET_NODE} --test "${web_dir}/compare.test.mjs" WORKING_DIRECTORY "${web_dir}")
set_tests_properties(web.e2e_compare PROPERTIES
  FIXTURES_REQUIRED web_node_modules RESOURCE_LOCK chromium TIMEOUT 300
  ENVIRONMENT "SYNOPSET_BINARY=$<TARGET_FILE:synopset>;SYNOPSET_DATASETS=${SYNOPSET_TRIMMED_RUNS}/duplex20-melt:${SYNOPSET_TRIMMED_RUNS}/duplex20-zstd-85C;SYNOPSET_E2E_OUT=${CMAKE_BINARY_DIR}/test-artifacts/web/compare")
