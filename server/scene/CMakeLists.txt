# server/scene: the one scene pipeline (issue 18). Loads a dataset's scene source (topology, store, design,
# model, colours, layouts, the world frame) and turns (frame, view, level, quality, pbc, palette) into a
# renderer::Scene. `synopset render`, REST images and streams are its clients. Pure code: no GL calls,
# no Beast, no JSON (it sees the renderer's scene types and pure helpers only).
add_library(synopset_scene
  src/levels.cpp
  src/strand_colours.cpp
  src/source.cpp
  src/frame_window.cpp
  src/scene_builder.cpp
)
add_library(synopset::scene ALIAS synopset_scene)
target_include_directories(synopset_scene PUBLIC include PRIVATE src)
target_link_libraries(synopset_scene PUBLIC synopset::trajectory synopset::analysis synopset::renderer synopset::playback glm::glm)
