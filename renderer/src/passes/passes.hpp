#pragma once
// The Ballchain post-processing chain, one pass per class (and file):
// geometry -> normal smoothing -> ambient occlusion -> shading -> halo (composited into accum), per
// layer; then anti-aliasing of the whole frame (accum -> aa).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "gl/gl_objects.hpp"
#include "passes/render_targets.hpp"
#include "synopset/renderer/draw_list.hpp"
#include "synopset/renderer/scene.hpp"

namespace synopset::renderer::passes {

/// Per-frame numbers the passes share.
struct FrameInfo {
  const View* view = nullptr;
  QualitySettings quality;
  float scale = 1.0f;  ///< internal / output pixels
  glm::vec2 near_far{0.1f, 100.0f};
  glm::vec2 tan_half_fov{0.5f, 0.5f};
  bool post_processing = true;  ///< false: no AO (ao = 1), no normal filter, no contour band
};

/// Draws a layer's impostor spheres and meshes into the G-buffer (normal+id, inside+halo,
/// contour+shade3d, depth).
class GeometryPass {
 public:
  GeometryPass();
  void run(const DrawLayer& layer, const FrameInfo& frame, RenderTargets& targets);
  /// Primitives the GPU generated for spheres and meshes since begin_frame() (GL_PRIMITIVES_GENERATED
  /// queries, read after the frame has finished).
  void begin_frame() { queries_used_ = 0; }
  std::array<std::uint64_t, 2> primitives_generated() const;

 private:
  void draw_meshes(const DrawLayer& layer, const FrameInfo& frame);
  /// Runs `draw` inside a primitives query that counts into slot (0 spheres, 1 meshes).
  template <typename Draw>
  void counted(int slot, Draw&& draw);
  std::vector<gl::Query> queries_;
  std::vector<int> query_slot_;
  std::size_t queries_used_ = 0;
  gl::Program spheres_, spheres_no_band_, meshes_;
  gl::VertexArray empty_vao_;
  gl::Buffer sphere_buf_, chain_buf_, inside_buf_, contour_buf_;
  std::size_t sphere_cap_ = 0, chain_cap_ = 0, inside_cap_ = 0, contour_cap_ = 0;
  std::vector<gl::Buffer> instance_bufs_;  // one per mesh draw of a layer
  std::vector<std::size_t> instance_caps_;
  std::vector<MeshInstance> fine_, coarse_;  // a batch split by level of detail
  struct UnitMesh {
    gl::VertexArray vao;
    gl::Buffer vertices, indices;
    int index_count = 0;
  };
  std::array<UnitMesh, 6> unit_meshes_;  // indexed by 3 * MeshKind + detail (0 fine, 1 coarse, 2 tiny)
};

/// Trilateral filter of the normal buffer into targets.smoothed.
class NormalSmoothingPass {
 public:
  NormalSmoothingPass();
  void run(const DrawLayer& layer, const FrameInfo& frame, RenderTargets& targets, GLuint vao);

 private:
  gl::Program program_;
};

/// Screen-space ambient occlusion into targets.ao.
class AmbientOcclusionPass {
 public:
  AmbientOcclusionPass();
  void run(const DrawLayer& layer, const FrameInfo& frame, RenderTargets& targets, GLuint vao);

 private:
  static constexpr int kMaxSamples = 32;  // ao.frag's u_spiral
  gl::Program program_;
  int spiral_samples_ = -1;  // the sample count u_spiral holds
};

/// Lighting of the inside colour into targets.shaded.
class ShadingPass {
 public:
  ShadingPass();
  void run(const FrameInfo& frame, RenderTargets& targets, GLuint vao);

 private:
  gl::Program program_;
};

/// Contour band (marked by the geometry pass) + composite with the layer's opacity into targets.accum.
class HaloPass {
 public:
  HaloPass();
  void run(const DrawLayer& layer, RenderTargets& targets, GLuint vao);

 private:
  gl::Program program_, opaque_;  // cross-fading (OKLab over the layer below), opaque
};

/// Anti-aliasing post filter (FXAA) of the composited frame: targets.accum -> targets.aa.
class AntiAliasPass {
 public:
  AntiAliasPass();
  void run(RenderTargets& targets, GLuint vao);

 private:
  gl::Program program_;
};

/// Binds texture `t` to unit `unit` and sets sampler uniform `name`.
void bind_texture(GLuint program, const char* name, int unit, const gl::Texture& t);
/// `source` with `#define definition` after its #version line (shader variants).
std::string with_define(const char* source, const std::string& definition);

}  // namespace synopset::renderer::passes
