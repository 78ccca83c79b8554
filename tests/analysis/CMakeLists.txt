add_executable(test_analysis
  hbond_test.cpp
  hb_mesh_test.cpp
  synopbond_table_test.cpp
  synopbond_faults_test.cpp
  smoothing_test.cpp
  events_test.cpp
  design_status_test.cpp
  trimmed_runs_test.cpp
)
target_link_libraries(test_analysis PRIVATE synopset::analysis synopset_test_main)
catch_discover_tests(test_analysis PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})

# Runs the synopset executable (`synopset bonds`) as a process.
add_executable(test_bonds_command bonds_command_test.cpp)
target_link_libraries(test_bonds_command PRIVATE synopset::trajectory synopset::analysis nlohmann_json::nlohmann_json
                      synopset_test_main)
add_dependencies(test_bonds_command synopset)
catch_discover_tests(test_bonds_command PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})
