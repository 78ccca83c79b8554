#include <algorithm>
#include <array>
#include <cmath>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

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
  const int samples = std::clamp(frame.quality.ao_samples, 0, kMaxSamples);
  glProgramUniform1i(p, glGetUniformLocation(p, "u_samples"), samples);
  if (samples != spiral_samples_) {
    std::array<glm::vec3, kMaxSamples> spiral{};
    for (int i = 0; i < samples; ++i) {
      const double a = (i + 0.5) / samples, angle = a * 6.2831853 * 2.618;
      spiral[std::size_t(i)] = glm::vec3(float(std::cos(angle)), float(std::sin(angle)), float(a));
    }
    glProgramUniform3fv(p, glGetUniformLocation(p, "u_spiral"), kMaxSamples, glm::value_ptr(spiral[0]));
    spiral_samples_ = samples;
  }
  glProgramUniform1f(p, glGetUniformLocation(p, "u_radius"), std::max(layer.ao_radius, 1e-4f));
  glProgramUniform1f(p, glGetUniformLocation(p, "u_intensity"), 1.0f);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace synopset::renderer::passes
