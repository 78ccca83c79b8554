#include "gl/gl_objects.hpp"

#include <atomic>
#include <cstdio>
#include <string>

#include "synopset/renderer/renderer.hpp"

namespace synopset::renderer::gl {
namespace {
std::atomic<int> g_live{0};
std::atomic<int> g_errors{0};

std::string shader_log(GLuint shader) {
  GLint len = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &len);
  std::string log(std::size_t(std::max(len, 1)), '\0');
  glGetShaderInfoLog(shader, len, nullptr, log.data());
  return log;
}

GLuint compile(const char* name, GLenum type, const char* src) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = shader_log(s);
    glDeleteShader(s);
    throw RendererError(std::string("shader ") + name +
                        (type == GL_VERTEX_SHADER ? " (vertex)" : " (fragment)") +
                        " failed to compile: " + log);
  }
  return s;
}
}  // namespace

int live_objects() {
  return g_live.load();
}
void count_created() {
  ++g_live;
}
void count_deleted() {
  --g_live;
}
int error_count() {
  return g_errors.load();
}
void add_error() {
  ++g_errors;
}

template <Kind K>
void Object<K>::reset() {
  if (name_ == 0) return;
  if constexpr (K == Kind::buffer) glDeleteBuffers(1, &name_);
  if constexpr (K == Kind::texture) glDeleteTextures(1, &name_);
  if constexpr (K == Kind::framebuffer) glDeleteFramebuffers(1, &name_);
  if constexpr (K == Kind::vertex_array) glDeleteVertexArrays(1, &name_);
  if constexpr (K == Kind::program) glDeleteProgram(name_);
  if constexpr (K == Kind::query) glDeleteQueries(1, &name_);
  name_ = 0;
  count_deleted();
}
template class Object<Kind::buffer>;
template class Object<Kind::texture>;
template class Object<Kind::framebuffer>;
template class Object<Kind::vertex_array>;
template class Object<Kind::program>;
template class Object<Kind::query>;

Query make_query(GLenum target) {
  GLuint n = 0;
  glCreateQueries(target, 1, &n);
  return Query(n);
}

Buffer make_buffer() {
  GLuint n = 0;
  glCreateBuffers(1, &n);
  return Buffer(n);
}

Texture make_texture(GLenum target, GLenum internal_format, int width, int height) {
  GLuint n = 0;
  glCreateTextures(target, 1, &n);
  glTextureStorage2D(n, 1, internal_format, width, height);
  glTextureParameteri(n, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTextureParameteri(n, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTextureParameteri(n, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(n, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  return Texture(n);
}

Framebuffer make_framebuffer() {
  GLuint n = 0;
  glCreateFramebuffers(1, &n);
  return Framebuffer(n);
}

VertexArray make_vertex_array() {
  GLuint n = 0;
  glCreateVertexArrays(1, &n);
  return VertexArray(n);
}

Program make_program(const char* name, const char* vertex_src, const char* fragment_src,
                     const char* fragment_library) {
  const GLuint vs = compile(name, GL_VERTEX_SHADER, vertex_src);
  GLuint fs = 0, lib = 0;
  try {
    fs = compile(name, GL_FRAGMENT_SHADER, fragment_src);
    if (fragment_library) lib = compile(name, GL_FRAGMENT_SHADER, fragment_library);
  } catch (...) {
    glDeleteShader(vs);
    if (fs) glDeleteShader(fs);
    throw;
  }
  Program p(glCreateProgram());
  glAttachShader(p.get(), vs);
  glAttachShader(p.get(), fs);
  if (lib) glAttachShader(p.get(), lib);
  glLinkProgram(p.get());
  glDeleteShader(vs);
  glDeleteShader(fs);
  if (lib) glDeleteShader(lib);
  GLint ok = 0;
  glGetProgramiv(p.get(), GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint len = 0;
    glGetProgramiv(p.get(), GL_INFO_LOG_LENGTH, &len);
    std::string log(std::size_t(std::max(len, 1)), '\0');
    glGetProgramInfoLog(p.get(), len, nullptr, log.data());
    throw RendererError(std::string("program ") + name + " failed to link: " + log);
  }
  return p;
}

void check_errors(const char* where) {
  const GLenum e = glGetError();
  if (e == GL_NO_ERROR) return;
  add_error();
  while (glGetError() != GL_NO_ERROR) {
  }
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", unsigned(e));
  throw RendererError(std::string(where) + ": GL error " + code);
}

void upload(Buffer& buffer, std::size_t& capacity, const void* data, std::size_t bytes) {
  if (!buffer) buffer = make_buffer(), capacity = 0;
  const std::size_t need = std::max<std::size_t>(bytes, 16);
  if (need > capacity) {
    capacity = std::max(need, capacity * 3 / 2);
    glNamedBufferData(buffer.get(), GLsizeiptr(capacity), nullptr, GL_DYNAMIC_DRAW);
  }
  if (bytes > 0) glNamedBufferSubData(buffer.get(), 0, GLsizeiptr(bytes), data);
}

}  // namespace synopset::renderer::gl
