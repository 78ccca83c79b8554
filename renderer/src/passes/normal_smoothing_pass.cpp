#include <algorithm>

#include "passes/passes.hpp"
#include "passes/shaders.hpp"

namespace synopset::renderer::passes {

NormalSmoothingPass::NormalSmoothingPass()
    : program_(gl::make_program("smooth_normals", shaders::fullscreen_vert, shaders::smooth_normals_frag)) {}

void NormalSmoothingPass::run(const DrawLayer& layer, const FrameInfo& frame, RenderTargets& t, GLuint vao) {
  const GLuint p = program_.get();
  glBindFramebuffer(GL_FRAMEBUFFER, t.smooth_fbo.get());
  glViewport(0, 0, t.width, t.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glUseProgram(p);
  bind_texture(p, "u_normal_id", 0, t.normal_id);
  bind_texture(p, "u_depth", 1, t.depth);
  glProgramUniform1i(p, glGetUniformLocation(p, "u_radius"), frame.quality.smoothing_radius_px);
  glProgramUniform2f(p, glGetUniformLocation(p, "u_near_far"), frame.near_far.x, frame.near_far.y);
  glProgramUniform1f(p, glGetUniformLocation(p, "u_sigma_depth"),
                     std::max(layer.halo_depth_threshold, 1e-4f));
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace synopset::renderer::passes
