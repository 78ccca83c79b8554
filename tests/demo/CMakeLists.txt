add_executable(test_demo demo_test.cpp)
target_link_libraries(test_demo PRIVATE synopset::demo synopset::trajectory synopset::analysis synopset_test_main)
catch_discover_tests(test_demo PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})
