#pragma once
// Move-only owners of GL object names. Every create/delete updates a process-wide count of live
// objects, so tests can check that everything is released.
#include <string>
#include <utility>

#include "gl/gl.hpp"

namespace synopset::renderer::gl {

/// GL objects currently alive in this process (all renderers).
int live_objects();
void count_created();
void count_deleted();

enum class Kind { buffer, texture, framebuffer, vertex_array, program, query };

template <Kind K>
class Object {
 public:
  Object() = default;
  explicit Object(GLuint name) : name_(name) {
    if (name_ != 0) count_created();
  }
  ~Object() { reset(); }
  Object(Object&& o) noexcept : name_(std::exchange(o.name_, 0)) {}
  Object& operator=(Object&& o) noexcept {
    if (this != &o) reset(), name_ = std::exchange(o.name_, 0);
    return *this;
  }
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;
  GLuint get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }
  void reset();

 private:
  GLuint name_ = 0;
};

using Buffer = Object<Kind::buffer>;
using Texture = Object<Kind::texture>;
using Framebuffer = Object<Kind::framebuffer>;
using VertexArray = Object<Kind::vertex_array>;
using Program = Object<Kind::program>;
using Query = Object<Kind::query>;

Buffer make_buffer();
Texture make_texture(GLenum target, GLenum internal_format, int width, int height);
Framebuffer make_framebuffer();
VertexArray make_vertex_array();
Query make_query(GLenum target);

/// Compiles and links a program from embedded sources; throws RendererError with the info log and
/// the shader's name.
/// `fragment_library`: a second fragment shader object linked in (functions the first declares).
Program make_program(const char* name, const char* vertex_src, const char* fragment_src,
                     const char* fragment_library = nullptr);

/// Throws RendererError("<where>: GL error 0x....") if glGetError reports one; counts errors.
void check_errors(const char* where);
/// GL errors seen so far (glGetError and KHR_debug error messages).
int error_count();
void add_error();

/// Uploads `bytes` into a buffer, growing it (never shrinking) as needed.
void upload(Buffer& buffer, std::size_t& capacity, const void* data, std::size_t bytes);

}  // namespace synopset::renderer::gl
