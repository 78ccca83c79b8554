add_executable(test_playback
  playback_clock_test.cpp
  playback_session_test.cpp
  selection_test.cpp
)
target_link_libraries(test_playback PRIVATE synopset::playback synopset_test_main)
catch_discover_tests(test_playback PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})
