# Synthetic datasets (SPEC §5 `synopset demo`): an ideal B-DNA origami-like tile with a scripted
# assembly or disassembly. Pure code: no GL, Beast or JSON.
add_library(synopset_demo
  src/tile.cpp
  src/script.cpp
  src/layout_files.cpp
  src/demo_writer.cpp
)
add_library(synopset::demo ALIAS synopset_demo)
target_include_directories(synopset_demo PUBLIC include PRIVATE src)
target_link_libraries(synopset_demo PUBLIC synopset::parallel glm::glm Threads::Threads)
target_link_libraries(synopset_demo PRIVATE PkgConfig::ZSTD)
