#include <algorithm>

#include "passes/passes.hpp"
#include "passes/shaders.hpp"

namespace synopset::renderer::passes {

AmbientOcclusionPass::AmbientOcclusionPass()
    : program_(gl::make_program("ao", shaders::fullscreen_vert, shaders::ao_frag)) {}

void AmbientOcclusionPass::run(const DrawLayer& layer, const FrameInfo& frame, RenderTargets& t, GLuint vao) {
  const GLuint p = program_.get();
  glBindFramebuffer(GL_FRAMEBUFFER, t.ao_fbo.get());
  glViewport(0, 0, t.width, t.height);
  glUseProgram(p);
  bind_texture(p, "u_normal_id", 0, frame.quality.smoothing_radius_px > 0 ? t.smoothed : t.normal_id);
  bind_texture(p, "u_depth", 1, t.depth);
  glProgramUniform2f(p, glGetUniformLocation(p, "u_near_far"), frame.near_far.x, frame.near_far.y);
  glProgramUniform2f(p, glGetUniformLocation(p, "u_tan_half_fov"), frame.tan_half_fov.x,
                     frame.tan_half_fov.y);
  glProgramUniform1i(p, glGetUniformLocation(p, "u_samples"), frame.quality.ao_samples);
  glProgramUniform1f(p, glGetUniformLocation(p, "u_radius"), std::max(layer.ao_radius, 1e-4f));
  glProgramUniform1f(p, glGetUniformLocation(p, "u_intensity"), 1.0f);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace synopset::renderer::passes
