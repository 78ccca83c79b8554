#include <algorithm>

#include "passes/passes.hpp"
#include "passes/shaders.hpp"

namespace synopset::renderer::passes {

HaloPass::HaloPass() : program_(gl::make_program("halo", shaders::fullscreen_vert, shaders::halo_frag)) {}

void HaloPass::run(const DrawLayer& layer, const FrameInfo& frame, RenderTargets& t, GLuint vao) {
  const GLuint p = program_.get();
  glBindFramebuffer(GL_FRAMEBUFFER, t.accum_fbo.get());
  glViewport(0, 0, t.width, t.height);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glUseProgram(p);
  bind_texture(p, "u_shaded", 0, t.shaded);
  bind_texture(p, "u_normal_id", 1, t.normal_id);
  bind_texture(p, "u_inside_halo", 2, t.inside_halo);
  bind_texture(p, "u_contour_shade", 3, t.contour_shade);
  bind_texture(p, "u_depth", 4, t.depth);
  glProgramUniform2f(p, glGetUniformLocation(p, "u_near_far"), frame.near_far.x, frame.near_far.y);
  glProgramUniform1f(p, glGetUniformLocation(p, "u_width"), frame.post_processing ? layer.halo_width_px * frame.scale : 0.0f);
  glProgramUniform1f(p, glGetUniformLocation(p, "u_depth_threshold"),
                     std::max(layer.halo_depth_threshold, 1e-4f));
  glProgramUniform1f(p, glGetUniformLocation(p, "u_opacity"), layer.opacity);
  glProgramUniform1i(p, glGetUniformLocation(p, "u_inner_ring"), frame.quality.halo_inner_ring ? 1 : 0);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDisable(GL_BLEND);
}

}  // namespace synopset::renderer::passes
