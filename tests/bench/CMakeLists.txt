# Benchmark programs (not tests: built, never registered with ctest). Convention: README.md here.
# Each owner adds one block; binaries go to ${CMAKE_BINARY_DIR}/bench.
add_executable(bench_trajectory bench_trajectory.cpp)
target_link_libraries(bench_trajectory PRIVATE synopset::trajectory synopset::demo)
set_target_properties(bench_trajectory PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")

# tests/bench/run: the table and JSON of every bench program's BENCH lines, and the calibration loop.
add_executable(bench_report bench_report.cpp)
target_link_libraries(bench_report PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
set_target_properties(bench_report PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bench")
