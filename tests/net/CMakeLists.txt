add_executable(test_net
  handlers_test.cpp
  rest_test.cpp
  rest_compare_test.cpp
  dataset_faults_test.cpp
  colours_test.cpp
  background_budget_test.cpp
  export_test.cpp
  progressive_dataset_test.cpp
  pair_test.cpp
  stop_signal_test.cpp
  occupancy_test.cpp
)
target_link_libraries(test_net PRIVATE synopset::net synopset::demo Boost::headers nlohmann_json::nlohmann_json
                                       spdlog::spdlog PkgConfig::ZSTD synopset_test_main)
target_compile_definitions(test_net PRIVATE SYNOPSET_PROTOCOL_FIXTURES="${SYNOPSET_PROTOCOL_FIXTURES}")
catch_discover_tests(test_net PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})

# Pure (no sockets, no GL): the stream's decisions, the events mapping and the render path's checks,
# through the module's private headers.
add_executable(test_net_policy stream_policy_test.cpp wire_events_test.cpp render_job_test.cpp lockstep_test.cpp)
target_include_directories(test_net_policy PRIVATE ${PROJECT_SOURCE_DIR}/server/net/src)
target_link_libraries(test_net_policy PRIVATE synopset::net synopset_test_main)
target_compile_definitions(test_net_policy PRIVATE SYNOPSET_PROTOCOL_FIXTURES="${SYNOPSET_PROTOCOL_FIXTURES}")
catch_discover_tests(test_net_policy PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})

# Sessions over loopback with the real renderer (llvmpipe).
add_executable(test_net_sessions session_gl_test.cpp hostile_client_gl_test.cpp pick_session_gl_test.cpp
                                 lockstep_session_gl_test.cpp select_session_gl_test.cpp)
target_link_libraries(test_net_sessions PRIVATE synopset::net synopset::demo Boost::headers nlohmann_json::nlohmann_json
                                                synopset_test_main)
catch_discover_tests(test_net_sessions PROPERTIES LABELS gl ${SYNOPSET_SKIP_PROPERTIES})

# Video jobs over REST with the real renderer, their files decoded back with libavformat; the render
# thread's queue order and background pacing.
add_executable(test_net_video video_jobs_gl_test.cpp render_queue_gl_test.cpp)
target_link_libraries(test_net_video PRIVATE synopset::net synopset::demo Boost::headers nlohmann_json::nlohmann_json
                                             synopset_test_video_decode synopset_test_main)
catch_discover_tests(test_net_video PROPERTIES LABELS gl ${SYNOPSET_SKIP_PROPERTIES})
