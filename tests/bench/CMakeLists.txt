# Benchmark programs (not tests: built, never registered with ctest). Convention: README.md here.
# Each owner adds one block; binaries go to ${CMAKE_BINARY_DIR}/bench.
add_executable(bench_trajectory bench_trajectory.cpp)
target_link_libraries(bench_trajectory PRIVATE synopset::trajectory synopset::demo)
set_target_properties(bench_trajectory PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")

# tests/bench/run: the table and JSON of every bench program's BENCH lines, and the calibration loop.
add_executable(bench_report bench_report.cpp)
target_link_libraries(bench_report PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
set_target_properties(bench_report PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")

# SynopBond table throughput (768 nt replicated, 10^5 nt demo), parse vs pairing split.
add_executable(bench_bonds bench_bonds.cpp)
target_link_libraries(bench_bonds PRIVATE synopset::analysis synopset::demo synopset_test_data)
set_target_properties(bench_bonds PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")

# Levels 1-4 frames/s (768 nt and 10^5 nt, 720p/1080p, interactive/full), render/read-back/JPEG apart.
add_executable(bench_render bench_render.cpp)
target_link_libraries(bench_render PRIVATE synopset_renderer_test_scenes synopset::analysis)
set_target_properties(bench_render PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")

# server: delivered frames/s and seek -> changed frame latency per level with 1, 4 and 16 clients on
# loopback; resident memory while serving the 10^5-nt dataset; a viewer's frames/s while a video job runs
# (--only-video: that alone).
add_executable(bench_server bench_server.cpp bench_compare.cpp)
target_link_libraries(bench_server PRIVATE synopset::net synopset::demo Boost::headers nlohmann_json::nlohmann_json)
set_target_properties(bench_server PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")

# pick: ms per `pick` on the server's path (draw list + ray cast, partner search), 768 nt, 1280x720.
add_executable(bench_pick bench_pick.cpp)
target_include_directories(bench_pick PRIVATE ${PROJECT_SOURCE_DIR}/server/net/src)
target_link_libraries(bench_pick PRIVATE synopset::net synopset::demo synopset_test_data)
set_target_properties(bench_pick PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
