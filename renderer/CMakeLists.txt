# renderer: scene types, layouts, representations (pure), and the headless GL backend (SPEC §7).
add_library(synopset_renderer STATIC
  src/layout.cpp
  src/layout_auto.cpp
  src/layout_fit.cpp
  src/layout_lanes.cpp
  src/orientation.cpp
  src/view.cpp
  src/colours.cpp
  src/quality.cpp
  src/ballchain.cpp
  src/level_common.cpp
  src/level1_progress_bar.cpp
  src/level2_heatbar_array.cpp
  src/level3_schematic2d.cpp
  src/level4_schematic3d.cpp
  src/dispatch.cpp
  src/emphasis.cpp
  src/image_codec.cpp
  src/layer_rect.cpp
  src/renderer.cpp
  src/gl/egl_context.cpp
  src/gl/gl_objects.cpp
  src/passes/render_targets.cpp
  src/passes/geometry_pass.cpp
  src/passes/normal_smoothing_pass.cpp
  src/passes/ao_pass.cpp
  src/passes/shading_pass.cpp
  src/passes/halo_pass.cpp
  src/passes/aa_pass.cpp
  # levels 5-7, transitions, camera
  src/atom_templates.cpp
  src/camera_auto.cpp
  src/transition_math.cpp
  src/transition_builders.cpp
  src/level5_precise_snakes.cpp
  src/level6_all_nt.cpp
  src/level7_atomistic.cpp
  src/pick.cpp
)
add_library(synopset::renderer ALIAS synopset_renderer)
target_include_directories(synopset_renderer PUBLIC include PRIVATE src)
target_link_libraries(synopset_renderer
  PUBLIC glm::glm
  PRIVATE OpenGL::OpenGL OpenGL::EGL PkgConfig::TURBOJPEG PkgConfig::PNG)
embed_text(synopset_renderer synopset::renderer::shaders
  shaders/impostor.vert shaders/impostor.frag
  shaders/mesh.vert shaders/mesh.frag
  shaders/fullscreen.vert
  shaders/smooth_normals.frag shaders/ao.frag shaders/shade.frag shaders/halo.frag shaders/fxaa.frag shaders/oklab.frag)
# The atom template table (renderer/data, made by tools/atom_templates.py), embedded.
add_library(synopset_renderer_data OBJECT)
embed_text(synopset_renderer_data synopset::renderer::data data/atom_templates.tsv)
target_link_libraries(synopset_renderer PRIVATE synopset_renderer_data)
