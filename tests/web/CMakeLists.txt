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
