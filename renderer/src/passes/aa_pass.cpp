#include "passes/passes.hpp"
#include "passes/shaders.hpp"

namespace synopset::renderer::passes {

AntiAliasPass::AntiAliasPass()
    : program_(gl::make_program("fxaa", shaders::fullscreen_vert, shaders::fxaa_frag)) {}

void AntiAliasPass::run(RenderTargets& t, GLuint vao) {
  const GLuint p = program_.get();
  glBindFramebuffer(GL_FRAMEBUFFER, t.aa_fbo.get());
  glViewport(0, 0, t.width, t.height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glUseProgram(p);
  bind_texture(p, "u_colour", 0, t.accum);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace synopset::renderer::passes
