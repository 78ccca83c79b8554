# Test executables mirror the modules; app/ holds the binary-level tests. File names state the tier:
# *_test.cpp pure (needs nothing), *_gl_test.cpp renders (GL, CTest label `gl`), *_process_test.cpp runs
# build/synopset as a process (only tests/app, the one place that waits for the executable).
# Tests write only to temp dirs. They read the repository's fixtures (tests/data, SYNOPSET_FIXTURES) and
# the external real samples under $SYNOPSET_TEST_DATA, looked up at run time (test_data.hpp; relative to
# the repository root, default ../shared/data). A test whose external data is absent prints
# "SKIPPED: <reason>" and exits with 77, which CTest reports as skipped (SYNOPSET_SKIP_PROPERTIES).
add_library(synopset_test_data STATIC test_data.cpp)
target_include_directories(synopset_test_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(synopset_test_data PUBLIC
  SYNOPSET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SYNOPSET_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/data")
add_library(synopset_test_main STATIC test_main.cpp)
target_link_libraries(synopset_test_main PUBLIC Catch2::Catch2 synopset_test_data)
set(SYNOPSET_SKIP_PROPERTIES SKIP_RETURN_CODE 77)
# Trimmed copies of the oxDNA runs, committed (tests/data/oxdna-runs/README.md): always present.
set(SYNOPSET_TRIMMED_RUNS "${CMAKE_CURRENT_SOURCE_DIR}/data/oxdna-runs")

add_subdirectory(parallel)
add_subdirectory(trajectory)
add_subdirectory(demo)
add_subdirectory(bench)
add_subdirectory(analysis)
add_subdirectory(renderer)
add_subdirectory(protocol)
add_subdirectory(playback)
add_subdirectory(scene)
add_subdirectory(structure)
add_subdirectory(video)
add_subdirectory(net)
add_subdirectory(app)
add_subdirectory(clients)
add_subdirectory(deploy)
add_subdirectory(web)
add_subdirectory(fuzz)
add_subdirectory(load)
