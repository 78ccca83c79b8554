# Pure (no GL, no sockets): the PDB and mmCIF writers on made-up structures, and frame structures
# against the level-7 spheres the renderer draws (renderer/src: build_draw_list), on the trimmed runs.
add_executable(test_structure writers_test.cpp frame_structure_test.cpp)
target_include_directories(test_structure PRIVATE ${PROJECT_SOURCE_DIR}/renderer/src)
target_link_libraries(test_structure PRIVATE synopset::structure synopset_test_main)
target_compile_definitions(test_structure PRIVATE SYNOPSET_TRIMMED_RUNS="${SYNOPSET_TRIMMED_RUNS}")
catch_discover_tests(test_structure PROPERTIES ${SYNOPSET_SKIP_PROPERTIES})
