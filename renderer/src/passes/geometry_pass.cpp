#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "passes/passes.hpp"
#include "passes/shaders.hpp"
#include "synopset/renderer/level_chains.hpp"

namespace synopset::renderer::passes {
namespace {

struct Vertex {
  glm::vec3 p, n;
};

/// Unit sphere (UV, 12 x 8; coarse 8 x 5; tiny 6 x 3) or unit cylinder along +z (10 sides; coarse 6; tiny
/// 4; open ends). `detail`: 0 fine, 1 coarse, 2 tiny.
/// Few triangles: All-NT draws one sphere and three cylinders per nucleotide, each a few pixels to a
/// few dozen wide, and the normal filter smooths the facets; 16 x 10 spheres cost llvmpipe twice the
/// time for no visible gain.
void build_mesh(MeshKind kind, int detail, std::vector<Vertex>& v, std::vector<std::uint32_t>& idx) {
  constexpr int kSphereSeg[3] = {12, 8, 6}, kCylinderSeg[3] = {10, 6, 4}, kRings[3] = {8, 5, 3};
  const int seg = kind == MeshKind::sphere ? kSphereSeg[detail] : kCylinderSeg[detail],
            rings = kRings[detail];
  if (kind == MeshKind::sphere) {
    for (int r = 0; r <= rings; ++r)
      for (int s = 0; s <= seg; ++s) {
        const float th = float(r) / rings * 3.14159265f, ph = float(s) / seg * 6.2831853f;
        const glm::vec3 p(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
        v.push_back({p, p});
      }
    for (int r = 0; r < rings; ++r)
      for (int s = 0; s < seg; ++s) {
        const std::uint32_t a = r * (seg + 1) + s, b = a + seg + 1;
        idx.insert(idx.end(), {a, b, a + 1, a + 1, b, b + 1});
      }
  } else {
    for (int z = 0; z <= 1; ++z)
      for (int s = 0; s <= seg; ++s) {
        const float ph = float(s) / seg * 6.2831853f;
        const glm::vec3 n(std::cos(ph), std::sin(ph), 0.0f);
        v.push_back({n + glm::vec3(0, 0, float(z)), n});
      }
    for (int s = 0; s < seg; ++s) {
      const std::uint32_t a = s, b = s + seg + 1;
      idx.insert(idx.end(), {a, a + 1, b, a + 1, b + 1, b});
    }
  }
}

}  // namespace

std::string with_define(const char* source, const std::string& definition) {
  std::string s(source);
  const std::size_t eol = s.find('\n');
  s.insert(eol == std::string::npos ? s.size() : eol + 1, "#define " + definition + "\n");
  return s;
}

void bind_texture(GLuint program, const char* name, int unit, const gl::Texture& t) {
  glBindTextureUnit(GLuint(unit), t.get());
  glProgramUniform1i(program, glGetUniformLocation(program, name), unit);
}

GeometryPass::GeometryPass()
    : spheres_(gl::make_program("impostor", shaders::impostor_vert, shaders::impostor_frag)),
      spheres_no_band_(gl::make_program("impostor_no_band", shaders::impostor_vert,
                                        with_define(shaders::impostor_frag, "NO_BAND").c_str())),
      meshes_(gl::make_program("mesh", shaders::mesh_vert, shaders::mesh_frag)),
      empty_vao_(gl::make_vertex_array()) {
  for (std::size_t u = 0; u < unit_meshes_.size(); ++u) {
    std::vector<Vertex> v;
    std::vector<std::uint32_t> idx;
    build_mesh(MeshKind(u / 3), int(u % 3), v, idx);
    UnitMesh& m = unit_meshes_[u];
    m.vao = gl::make_vertex_array();
    m.vertices = gl::make_buffer();
    m.indices = gl::make_buffer();
    glNamedBufferData(m.vertices.get(), GLsizeiptr(v.size() * sizeof(Vertex)), v.data(), GL_STATIC_DRAW);
    glNamedBufferData(m.indices.get(), GLsizeiptr(idx.size() * 4), idx.data(), GL_STATIC_DRAW);
    glVertexArrayVertexBuffer(m.vao.get(), 0, m.vertices.get(), 0, sizeof(Vertex));
    glVertexArrayElementBuffer(m.vao.get(), m.indices.get());
    for (GLuint a = 0; a < 2; ++a) {
      glEnableVertexArrayAttrib(m.vao.get(), a);
      glVertexArrayAttribFormat(m.vao.get(), a, 3, GL_FLOAT, GL_FALSE, a * sizeof(glm::vec3));
      glVertexArrayAttribBinding(m.vao.get(), a, 0);
    }
    m.index_count = int(idx.size());
  }
  gl::check_errors("GeometryPass()");
}

template <typename Draw>
void GeometryPass::counted(int slot, Draw&& draw) {
  if (queries_used_ == queries_.size()) {
    queries_.push_back(gl::make_query(GL_PRIMITIVES_GENERATED));
    query_slot_.push_back(0);
  }
  const std::size_t q = queries_used_++;
  query_slot_[q] = slot;
  glBeginQuery(GL_PRIMITIVES_GENERATED, queries_[q].get());
  draw();
  glEndQuery(GL_PRIMITIVES_GENERATED);
}

std::array<std::uint64_t, 2> GeometryPass::primitives_generated() const {
  std::array<std::uint64_t, 2> sum{0, 0};
  for (std::size_t q = 0; q < queries_used_; ++q) {
    GLuint64 n = 0;
    glGetQueryObjectui64v(queries_[q].get(), GL_QUERY_RESULT, &n);
    sum[std::size_t(query_slot_[q])] += n;
  }
  return sum;
}

void GeometryPass::run(const DrawLayer& layer, const FrameInfo& frame, RenderTargets& t) {
  glBindFramebuffer(GL_FRAMEBUFFER, t.geometry_fbo.get());
  glViewport(0, 0, t.width, t.height);
  const float zero[4] = {0.5f, 0.5f, 1.0f, 0.0f}, clear_colour[4] = {0, 0, 0, 0};
  glClearBufferfv(GL_COLOR, 0, zero);
  glClearBufferfv(GL_COLOR, 1, clear_colour);
  glClearBufferfv(GL_COLOR, 2, clear_colour);
  const float one = 1.0f;
  glClearBufferfv(GL_DEPTH, 0, &one);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  const glm::mat4& view = frame.view->view;
  const glm::mat4& proj = frame.view->proj;
  if (!layer.spheres.empty() && !layer.chains.empty()) {
    gl::upload(sphere_buf_, sphere_cap_, layer.spheres.data(), layer.spheres.size() * sizeof(SphereInstance));
    gl::upload(chain_buf_, chain_cap_, layer.chains.data(), layer.chains.size() * sizeof(ChainParams));
    gl::upload(inside_buf_, inside_cap_, layer.inside_colours.data(), layer.inside_colours.size() * 4);
    gl::upload(contour_buf_, contour_cap_, layer.contour_colours.data(), layer.contour_colours.size() * 4);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, sphere_buf_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 1, chain_buf_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 2, inside_buf_.get());
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 3, contour_buf_.get());
    const float band = frame.post_processing ? std::clamp(layer.halo_band, 0.0f, kMaxHaloBand) : 0.0f;
    const GLuint p = band > 0.0f ? spheres_.get() : spheres_no_band_.get();
    glUseProgram(p);
    glProgramUniformMatrix4fv(p, glGetUniformLocation(p, "u_view"), 1, GL_FALSE, glm::value_ptr(view));
    glProgramUniformMatrix4fv(p, glGetUniformLocation(p, "u_proj"), 1, GL_FALSE, glm::value_ptr(proj));
    glProgramUniform4fv(p, glGetUniformLocation(p, "u_edges"), 1, glm::value_ptr(layer.sequential_edges));
    glProgramUniform3fv(p, glGetUniformLocation(p, "u_seq_colours"), 4,
                        glm::value_ptr(layer.sequential_colours[0]));
    glProgramUniform1f(p, glGetUniformLocation(p, "u_halo_band"), band);
    glProgramUniform1f(p, glGetUniformLocation(p, "u_pixel_size"),
                       2.0f * frame.tan_half_fov.y / float(t.height));
    glBindVertexArray(empty_vao_.get());
    // In chunks, each flushed: llvmpipe then rasterizes one chunk while the next is set up. As one draw,
    // 117,823 spheres at 10^5 nt took 237 ms where these chunks take 81 ms.
    constexpr std::size_t kChunk = 32768;
    const GLint base_loc = glGetUniformLocation(p, "u_instance_base");
    for (std::size_t first = 0; first < layer.spheres.size(); first += kChunk) {
      const std::size_t n = std::min(kChunk, layer.spheres.size() - first);
      glProgramUniform1i(p, base_loc, GLint(first));
      counted(0, [&] { glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, GLsizei(n)); });
      glFlush();
    }
  }
  draw_meshes(layer, frame);
  gl::check_errors("GeometryPass::run");
}

void GeometryPass::draw_meshes(const DrawLayer& layer, const FrameInfo& frame) {
  const GLuint p = meshes_.get();
  glUseProgram(p);
  glProgramUniformMatrix4fv(p, glGetUniformLocation(p, "u_view"), 1, GL_FALSE,
                            glm::value_ptr(frame.view->view));
  glProgramUniformMatrix4fv(p, glGetUniformLocation(p, "u_proj"), 1, GL_FALSE,
                            glm::value_ptr(frame.view->proj));
  std::size_t draws = 0;
  // Each draw reads its own instance buffer: rewriting one that a queued draw still reads would make
  // llvmpipe wait for it.
  auto draw = [&](MeshKind kind, int detail, const MeshInstance* data, std::size_t count) {
    if (count == 0) return;
    if (draws == instance_bufs_.size()) instance_bufs_.emplace_back(), instance_caps_.push_back(0);
    gl::upload(instance_bufs_[draws], instance_caps_[draws], data, count * sizeof(MeshInstance));
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 4, instance_bufs_[draws].get());
    ++draws;
    const UnitMesh& m = unit_meshes_[3 * std::size_t(kind) + std::size_t(detail)];
    glBindVertexArray(m.vao.get());
    counted(1, [&] {
      glDrawElementsInstanced(GL_TRIANGLES, m.index_count, GL_UNSIGNED_INT, nullptr, GLsizei(count));
    });
  };
  for (const MeshBatch& batch : layer.meshes) {
    if (batch.fine.size() != batch.instances.size() || !batch.coarse) {
      const int detail = !batch.coarse ? 0 : batch.tiny ? 2 : 1;
      draw(batch.kind, detail, batch.instances.data(), batch.instances.size());
      continue;
    }
    fine_.clear();
    coarse_.clear();
    for (std::size_t i = 0; i < batch.instances.size(); ++i)
      (batch.fine[i] ? fine_ : coarse_).push_back(batch.instances[i]);
    draw(batch.kind, 0, fine_.data(), fine_.size());
    draw(batch.kind, 1, coarse_.data(), coarse_.size());
  }
}

}  // namespace synopset::renderer::passes
