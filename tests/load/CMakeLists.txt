# The load-and-fault test (label `load`): 50 viewers at 320x180 against one `synopset serve` under a
# seek storm, an image storm and a truncate/restore loop for 60 s (load_test.py says what must hold).
# It runs alone (RUN_SERIAL): it loads every core on purpose. The same clients drive scripts/sanitize.sh's
# hostile-client smoke test (hostile_smoke.py).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME load.viewers_under_faults
         COMMAND ${Python3_EXECUTABLE} "${CMAKE_CURRENT_SOURCE_DIR}/load_test.py" "$<TARGET_FILE:synopset>"
                 "${SYNOPSET_TRIMMED_RUNS}/duplex20-melt" --seconds 60 --viewers 50)
set_tests_properties(load.viewers_under_faults PROPERTIES LABELS load RUN_SERIAL ON TIMEOUT 300)
