# Renderer tests. Pure tests (layouts, Ballchain sampling, level geometry, transitions, camera) need no
# GL; GL tests render with llvmpipe through headless EGL and carry the CTest label `gl`.
add_library(synopset_renderer_test_scenes STATIC test_scenes.cpp)
target_link_libraries(synopset_renderer_test_scenes PUBLIC synopset::renderer synopset::trajectory synopset_test_data)
target_include_directories(synopset_renderer_test_scenes PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The tests reach the renderer's private headers (levels 5-7, transitions, atom templates) here; other
# modules see only renderer/include.
target_include_directories(synopset_renderer_test_scenes PUBLIC ${PROJECT_SOURCE_DIR}/renderer/src)

add_executable(test_renderer
  layout_test.cpp
  layout_auto_test.cpp
  ballchain_test.cpp
  level_chains_test.cpp
  colours_test.cpp
  image_codec_test.cpp
  atom_templates_test.cpp
  camera_auto_test.cpp
  orientation_test.cpp
  layout_fit_test.cpp
  transition_math_test.cpp
  emphasis_test.cpp
  layer_rect_test.cpp
)
target_link_libraries(test_renderer PRIVATE synopset_renderer_test_scenes synopset::analysis synopset::demo synopset_test_main)
catch_discover_tests(test_renderer PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})

add_executable(test_renderer_gl
  render_gl_test.cpp
  look_gl_test.cpp
  camera_coverage_gl_test.cpp
)
target_link_libraries(test_renderer_gl PRIVATE synopset_renderer_test_scenes synopset_test_main)
catch_discover_tests(test_renderer_gl PROPERTIES LABELS gl ${SYNOPSET_SKIP_PROPERTIES})

add_executable(renderer_smoke smoke_render.cpp)
target_link_libraries(renderer_smoke PRIVATE synopset_renderer_test_scenes)

# Levels 5-7 and transitions on real data (pure), and their GL tests.
add_executable(test_renderer_levels
  level5_precise_snakes_test.cpp
  level6_all_nt_test.cpp
  level7_atomistic_test.cpp
)
target_link_libraries(test_renderer_levels PRIVATE synopset_renderer_test_scenes synopset::analysis synopset_test_main)
catch_discover_tests(test_renderer_levels PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})
add_executable(test_renderer_levels_gl transition_gl_test.cpp level6_all_nt_gl_test.cpp level7_atomistic_gl_test.cpp
  pick_gl_test.cpp selection_gl_test.cpp)
target_link_libraries(test_renderer_levels_gl PRIVATE synopset_renderer_test_scenes synopset::analysis synopset_test_main)
catch_discover_tests(test_renderer_levels_gl PROPERTIES LABELS gl ${SYNOPSET_SKIP_PROPERTIES})
# Benchmark of levels 5-7 and transitions (a program, not a test; see tests/bench/README.md).
add_executable(bench_levels ${PROJECT_SOURCE_DIR}/tests/bench/bench_levels.cpp)
target_link_libraries(bench_levels PRIVATE synopset_renderer_test_scenes)
target_include_directories(bench_levels PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(bench_levels PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
