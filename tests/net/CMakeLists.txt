add_executable(test_net
  handlers_test.cpp
  rest_test.cpp
  dataset_faults_test.cpp
)
target_link_libraries(test_net PRIVATE synopset::net synopset::demo Boost::headers nlohmann_json::nlohmann_json
                                       spdlog::spdlog synopset_test_main)
catch_discover_tests(test_net PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})

# Sessions over loopback with the real renderer (llvmpipe).
add_executable(test_net_sessions session_gl_test.cpp hostile_client_gl_test.cpp)
target_link_libraries(test_net_sessions PRIVATE synopset::net synopset::demo Boost::headers synopset_test_main)
catch_discover_tests(test_net_sessions PROPERTIES LABELS gl ${SYNOPSET_SKIP_PROPERTIES})
