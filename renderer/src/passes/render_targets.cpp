#include "passes/render_targets.hpp"

#include <string>

#include "synopset/renderer/renderer.hpp"

namespace synopset::renderer::passes {
namespace {

gl::Framebuffer colour_fbo(const gl::Texture& t, const char* name) {
  gl::Framebuffer f = gl::make_framebuffer();
  glNamedFramebufferTexture(f.get(), GL_COLOR_ATTACHMENT0, t.get(), 0);
  if (glCheckNamedFramebufferStatus(f.get(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RendererError(std::string("framebuffer ") + name + " is incomplete");
  return f;
}

}  // namespace

void RenderTargets::ensure(int w, int h, int ow, int oh) {
  if (w == width && h == height && ow == out_width && oh == out_height) return;
  width = w, height = h, out_width = ow, out_height = oh;
  normal_id = gl::make_texture(GL_TEXTURE_2D, GL_RGBA8, w, h);
  inside_halo = gl::make_texture(GL_TEXTURE_2D, GL_RGBA8, w, h);
  contour_shade = gl::make_texture(GL_TEXTURE_2D, GL_RGBA8, w, h);
  depth = gl::make_texture(GL_TEXTURE_2D, GL_DEPTH_COMPONENT32F, w, h);
  smoothed = gl::make_texture(GL_TEXTURE_2D, GL_RGBA8, w, h);
  ao = gl::make_texture(GL_TEXTURE_2D, GL_R8, w, h);
  shaded = gl::make_texture(GL_TEXTURE_2D, GL_RGBA8, w, h);
  accum = gl::make_texture(GL_TEXTURE_2D, GL_RGBA8, w, h);
  aa = gl::make_texture(GL_TEXTURE_2D, GL_RGBA8, w, h);

  geometry_fbo = gl::make_framebuffer();
  glNamedFramebufferTexture(geometry_fbo.get(), GL_COLOR_ATTACHMENT0, normal_id.get(), 0);
  glNamedFramebufferTexture(geometry_fbo.get(), GL_COLOR_ATTACHMENT1, inside_halo.get(), 0);
  glNamedFramebufferTexture(geometry_fbo.get(), GL_COLOR_ATTACHMENT2, contour_shade.get(), 0);
  glNamedFramebufferTexture(geometry_fbo.get(), GL_DEPTH_ATTACHMENT, depth.get(), 0);
  const GLenum bufs[3] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glNamedFramebufferDrawBuffers(geometry_fbo.get(), 3, bufs);
  if (glCheckNamedFramebufferStatus(geometry_fbo.get(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RendererError("framebuffer geometry is incomplete");
  smooth_fbo = colour_fbo(smoothed, "smooth");
  ao_fbo = colour_fbo(ao, "ao");
  shade_fbo = colour_fbo(shaded, "shade");
  accum_fbo = colour_fbo(accum, "accum");
  aa_fbo = colour_fbo(aa, "aa");
  if (scaled()) {
    output = gl::make_texture(GL_TEXTURE_2D, GL_RGBA8, ow, oh);
    output_fbo = colour_fbo(output, "output");
  } else {
    output = gl::Texture();
    output_fbo = gl::Framebuffer();
  }
  gl::check_errors("RenderTargets::ensure");
}

}  // namespace synopset::renderer::passes
