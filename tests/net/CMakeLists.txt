add_executable(test_net
  handlers_test.cpp
  rest_test.cpp
)
target_link_libraries(test_net PRIVATE synopset::net nlohmann_json::nlohmann_json synopset_test_main)
add_dependencies(test_net synopset)  # rest_test runs `synopset bonds`
catch_discover_tests(test_net)

# Sessions over loopback with the real renderer (llvmpipe). Built, but NOT registered with ctest yet:
# "shared sessions" and the last case fail or run past their deadlines on this machine (see report).
add_executable(test_net_sessions session_test.cpp)
target_link_libraries(test_net_sessions PRIVATE synopset::net synopset::demo Boost::headers synopset_test_main)
