add_executable(test_analysis
  hbond_test.cpp
  hb_mesh_test.cpp
  synopbond_table_test.cpp
  synopbond_faults_test.cpp
  smoothing_test.cpp
  events_test.cpp
  comparison_test.cpp
  design_status_test.cpp
  trimmed_runs_test.cpp
  occupancy_test.cpp
)
target_link_libraries(test_analysis PRIVATE synopset::analysis synopset_test_main)
# The per-nucleotide store's range logic is tested directly (occupancy_test.cpp).
target_include_directories(test_analysis PRIVATE ${PROJECT_SOURCE_DIR}/server/analysis/src)
catch_discover_tests(test_analysis PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})
