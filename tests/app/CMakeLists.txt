# Binary-level tests: each runs build/synopset as a process (`info`, `bonds`, `demo`, `serve`, `export`), so this
# is the only test program that waits for the whole application (Beast and the renderer included).
add_executable(test_app
  info_command_process_test.cpp
  bonds_command_process_test.cpp
  bond_files_process_test.cpp
  demo_command_process_test.cpp
  rest_bonds_process_test.cpp
  serve_command_process_test.cpp
  serve_faults_process_test.cpp
  export_command_process_test.cpp
)
target_link_libraries(test_app PRIVATE synopset::net synopset::demo synopset::analysis synopset::trajectory
                                       Boost::headers nlohmann_json::nlohmann_json synopset_test_main)
target_compile_definitions(test_app PRIVATE SYNOPSET_BINARY="$<TARGET_FILE:synopset>")
add_dependencies(test_app synopset)
catch_discover_tests(test_app PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})

# The same, with the real renderer (llvmpipe): REST images and `synopset render` of one frame, and the
# two giving the same pixels (one scene pipeline).
# `synopset video`: its files decoded back (tests/video/video_decode).
add_executable(test_app_gl status_image_gl_process_test.cpp render_parity_gl_process_test.cpp
                           video_command_gl_process_test.cpp render_select_gl_process_test.cpp)
target_include_directories(test_app_gl PRIVATE ${PROJECT_SOURCE_DIR}/tests/net)
target_link_libraries(test_app_gl PRIVATE synopset::net synopset::demo synopset::analysis Boost::headers
                                          nlohmann_json::nlohmann_json synopset_test_video_decode
                                          synopset_test_main)
target_compile_definitions(test_app_gl PRIVATE SYNOPSET_BINARY="$<TARGET_FILE:synopset>"
                                             SYNOPSET_TRIMMED_RUNS="${SYNOPSET_TRIMMED_RUNS}")
add_dependencies(test_app_gl synopset)
catch_discover_tests(test_app_gl PROPERTIES LABELS gl ${SYNOPSET_SKIP_PROPERTIES})
