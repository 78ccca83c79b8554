add_executable(test_protocol
  messages_test.cpp
  frame_header_test.cpp
)
target_link_libraries(test_protocol PRIVATE synopset::protocol nlohmann_json::nlohmann_json synopset_test_main)
target_compile_definitions(test_protocol PRIVATE SYNOPSET_PROTOCOL_FIXTURES="${SYNOPSET_PROTOCOL_FIXTURES}")
catch_discover_tests(test_protocol PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})
