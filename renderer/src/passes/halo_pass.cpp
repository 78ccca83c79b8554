#include "passes/passes.hpp"
#include "passes/shaders.hpp"

namespace synopset::renderer::passes {

HaloPass::HaloPass()
    : program_(gl::make_program("halo", shaders::fullscreen_vert, shaders::halo_frag, shaders::oklab_frag)) {}

void HaloPass::run(const DrawLayer& layer, RenderTargets& t, GLuint vao) {
  const GLuint p = program_.get();
  glBindFramebuffer(GL_FRAMEBUFFER, t.accum_fbo.get());
  glViewport(0, 0, t.width, t.height);
  glDisable(GL_BLEND);
  glUseProgram(p);
  if (layer.opacity < 1.0f) {
    // The shader reads each pixel of accum once before writing it (the layer below, for the OKLab
    // cross-fade): allowed after a texture barrier.
    glTextureBarrier();
    bind_texture(p, "u_below", 4, t.accum);
  } else {
    // An opaque layer does not read the layer below: no feedback loop, no barrier (llvmpipe flushes
    // and waits on each).
    bind_texture(p, "u_below", 4, t.shaded);
  }
  bind_texture(p, "u_shaded", 0, t.shaded);
  bind_texture(p, "u_inside_halo", 1, t.inside_halo);
  bind_texture(p, "u_contour_shade", 2, t.contour_shade);
  bind_texture(p, "u_depth", 3, t.depth);
  glProgramUniform1f(p, glGetUniformLocation(p, "u_opacity"), layer.opacity);
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace synopset::renderer::passes
