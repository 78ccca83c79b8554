# Pure (no GL, no sockets): the scene pipeline's rules, its frame window (through the module's private
# headers), its loading and its scenes, on the committed trimmed oxDNA runs.
add_executable(test_scene levels_test.cpp frame_window_test.cpp source_test.cpp scene_builder_test.cpp)
target_include_directories(test_scene PRIVATE ${PROJECT_SOURCE_DIR}/server/scene/src)
target_link_libraries(test_scene PRIVATE synopset::scene synopset::demo synopset_test_main)
target_compile_definitions(test_scene PRIVATE SYNOPSET_TRIMMED_RUNS="${SYNOPSET_TRIMMED_RUNS}")
catch_discover_tests(test_scene PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})
