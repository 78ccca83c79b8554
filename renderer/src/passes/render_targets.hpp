#pragma once
#include "gl/gl_objects.hpp"

namespace synopset::renderer::passes {

/// The textures and framebuffers of one frame at the internal resolution, plus the output-size
/// target when the internal resolution is lower. Recreated only when a size changes.
struct RenderTargets {
  int width = 0, height = 0;                                 ///< internal
  int out_width = 0, out_height = 0;                         ///< output
  gl::Texture normal_id, inside_halo, contour_shade, depth;  // G-buffer
  gl::Texture smoothed, ao, shaded, accum, aa, output;
  gl::Framebuffer geometry_fbo, smooth_fbo, ao_fbo, shade_fbo, accum_fbo, aa_fbo, output_fbo;

  /// (Re)allocates for these sizes; no-op when unchanged. Throws RendererError on an incomplete FBO.
  void ensure(int internal_w, int internal_h, int output_w, int output_h);
  bool scaled() const { return width != out_width || height != out_height; }
};

}  // namespace synopset::renderer::passes
