add_executable(test_trajectory
  topology_test.cpp
  frame_parser_test.cpp
  frame_parser_numbers_test.cpp
  store_test.cpp
  store_real_data_test.cpp
  zstd_test.cpp
  progressive_index_test.cpp
)
target_link_libraries(test_trajectory PRIVATE synopset::trajectory synopset_test_main PkgConfig::ZSTD)
catch_discover_tests(test_trajectory PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})
