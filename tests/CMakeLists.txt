# Test executables mirror the modules. Pure tests need nothing; GL tests carry the CTest label `gl`.
# Tests read the real samples from ../shared/data (SYNOPSET_SHARED_DATA) and write only to temp dirs.
get_filename_component(SYNOPSET_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" ABSOLUTE)
add_library(synopset_test_main STATIC test_main.cpp)
target_link_libraries(synopset_test_main PUBLIC Catch2::Catch2)
target_compile_definitions(synopset_test_main PUBLIC
  SYNOPSET_SHARED_DATA="${SYNOPSET_SHARED_DATA}"
  SYNOPSET_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
  SYNOPSET_BINARY="$<TARGET_FILE:synopset>")

add_subdirectory(trajectory)
add_subdirectory(demo)
add_subdirectory(bench)
add_subdirectory(analysis)
add_subdirectory(renderer)
add_subdirectory(protocol)
add_subdirectory(playback)
add_subdirectory(net)
add_subdirectory(deploy)
add_subdirectory(web)
