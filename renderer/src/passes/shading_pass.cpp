#include "passes/passes.hpp"
#include "passes/shaders.hpp"

namespace synopset::renderer::passes {

ShadingPass::ShadingPass()
    : program_(gl::make_program("shade", shaders::fullscreen_vert, shaders::shade_frag)) {}

void ShadingPass::run(const FrameInfo& frame, RenderTargets& t, GLuint vao) {
  const GLuint p = program_.get();
  glBindFramebuffer(GL_FRAMEBUFFER, t.shade_fbo.get());
  glViewport(0, 0, t.width, t.height);
  glUseProgram(p);
  bind_texture(p, "u_normal_id", 0, frame.quality.smoothing_radius_px > 0 ? t.smoothed : t.normal_id);
  bind_texture(p, "u_inside_halo", 1, t.inside_halo);
  bind_texture(p, "u_contour_shade", 2, t.contour_shade);
  bind_texture(p, "u_ao", 3, t.ao);
  bind_texture(p, "u_depth", 4, t.depth);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace synopset::renderer::passes
