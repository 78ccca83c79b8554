#pragma once
// Shader sources embedded at build time from renderer/shaders (embed_text in CMakeLists.txt).
namespace synopset::renderer::shaders {
extern const char* const impostor_vert;
extern const char* const impostor_frag;
extern const char* const mesh_vert;
extern const char* const mesh_frag;
extern const char* const fullscreen_vert;
extern const char* const smooth_normals_frag;
extern const char* const ao_frag;
extern const char* const shade_frag;
extern const char* const halo_frag;
extern const char* const fxaa_frag;
extern const char* const oklab_frag;  ///< functions linked into halo
}  // namespace synopset::renderer::shaders
