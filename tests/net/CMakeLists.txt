add_executable(test_net
  handlers_test.cpp
  rest_test.cpp
  serve_command_test.cpp
  dataset_faults_test.cpp
  colours_test.cpp
  serve_faults_test.cpp
)
target_link_libraries(test_net PRIVATE synopset::net synopset::demo Boost::headers nlohmann_json::nlohmann_json
                                       spdlog::spdlog synopset_test_main)
add_dependencies(test_net synopset)  # rest_test runs `synopset bonds`
catch_discover_tests(test_net PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})

# Sessions over loopback with the real renderer (llvmpipe).
add_executable(test_net_sessions session_test.cpp hostile_client_test.cpp status_image_test.cpp)
target_link_libraries(test_net_sessions PRIVATE synopset::net synopset::demo Boost::headers synopset_test_main)
add_dependencies(test_net_sessions synopset)  # status_image_test runs `synopset render`
catch_discover_tests(test_net_sessions PROPERTIES LABELS gl ${SYNOPSET_SKIP_PROPERTIES})
