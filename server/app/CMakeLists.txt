add_executable(synopset
  main.cpp
  cmd_info.cpp
  cmd_serve.cpp
  cmd_render.cpp
  cmd_bonds.cpp
  bond_files.cpp
  cmd_demo.cpp
  cmd_export.cpp
  cmd_video.cpp
  dataset_inputs.cpp
)
target_link_libraries(synopset PRIVATE synopset::renderer synopset::scene synopset::structure synopset::analysis)
target_link_libraries(synopset PRIVATE synopset::trajectory CLI11::CLI11 nlohmann_json::nlohmann_json)
target_link_libraries(synopset PRIVATE synopset::net synopset::demo synopset::video spdlog::spdlog)
target_compile_definitions(synopset PRIVATE SYNOPSET_WEB_ROOT="${PROJECT_SOURCE_DIR}/web-client")
# The executable is build/synopset (SPEC §5), whatever the build tree layout.
set_target_properties(synopset PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
