#include "synopset/renderer/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include "gl/egl_context.hpp"
#include "gl/gl_objects.hpp"
#include "passes/passes.hpp"
#include "synopset/renderer/representation.hpp"

namespace synopset::renderer {
namespace {

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

void APIENTRY debug_callback(GLenum, GLenum type, GLuint, GLenum severity, GLsizei, const GLchar* message,
                             const void* user) {
  if (type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH) {
    gl::add_error();
    auto* last = static_cast<std::string*>(const_cast<void*>(user));
    *last = message;
  }
}

}  // namespace

struct Renderer::Impl {
  std::unique_ptr<gl::EglContext> egl;
  std::string description;
  std::string last_debug_message;
  // Passes and targets exist only after the context: members are destroyed in reverse order,
  // so GL objects go before the context.
  std::unique_ptr<passes::GeometryPass> geometry;
  std::unique_ptr<passes::NormalSmoothingPass> smoothing;
  std::unique_ptr<passes::AmbientOcclusionPass> ao;
  std::unique_ptr<passes::ShadingPass> shading;
  std::unique_ptr<passes::HaloPass> halo;
  passes::RenderTargets targets;
  gl::VertexArray empty_vao;

  ~Impl() {
    if (egl) egl->make_current();
    empty_vao = gl::VertexArray();
    targets = passes::RenderTargets();
    halo.reset(), shading.reset(), ao.reset(), smoothing.reset(), geometry.reset();
  }
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

std::unique_ptr<Renderer> Renderer::create(const RendererOptions& options) {
  auto impl = std::make_unique<Impl>();
  const EglPlatform platform = gl::platform_from_environment(options.platform);
  impl->egl = gl::EglContext::create(platform, options.debug);
  const char* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  impl->description = "EGL platform: " + impl->egl->platform_name() + ", " + (renderer ? renderer : "?") +
                      ", " + (version ? version : "?");
  glEnable(GL_DEBUG_OUTPUT);
  if (options.debug) glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(debug_callback, &impl->last_debug_message);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  impl->geometry = std::make_unique<passes::GeometryPass>();
  impl->smoothing = std::make_unique<passes::NormalSmoothingPass>();
  impl->ao = std::make_unique<passes::AmbientOcclusionPass>();
  impl->shading = std::make_unique<passes::ShadingPass>();
  impl->halo = std::make_unique<passes::HaloPass>();
  impl->empty_vao = gl::make_vertex_array();
  gl::check_errors("Renderer::create");
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

std::string Renderer::description() const {
  return impl_->description;
}
int Renderer::gl_error_count() const {
  return gl::error_count();
}
int Renderer::live_gl_objects() const {
  return gl::live_objects();
}

Image Renderer::render(const Scene& scene) {
  Image img;
  render(scene, img);
  return img;
}

void Renderer::render(const Scene& scene, Image& out) {
  const auto t0 = std::chrono::steady_clock::now();
  DrawList list = build_draw_list(scene);
  const double build_ms = ms_since(t0);
  render_draw_list(list, scene.quality, out);
  timings_.build_ms = build_ms;
}

void Renderer::render_draw_list(const DrawList& list, Quality quality, Image& out) {
  Impl& m = *impl_;
  m.egl->make_current();
  const auto t0 = std::chrono::steady_clock::now();
  const View& view = list.view;
  passes::FrameInfo frame;
  frame.view = &view;
  frame.quality = quality_settings(quality);
  const int ow = std::max(view.width, 1), oh = std::max(view.height, 1);
  const int iw = std::max(1, int(std::lround(float(ow) * frame.quality.resolution_scale)));
  const int ih = std::max(1, int(std::lround(float(oh) * frame.quality.resolution_scale)));
  frame.scale = float(ih) / float(oh);
  frame.near_far = {view.near_plane, view.far_plane};
  const float ty = std::tan(0.5f * view.fov_y);
  frame.tan_half_fov = {ty * float(ow) / float(oh), ty};
  m.targets.ensure(iw, ih, ow, oh);

  const float bg[4] = {list.background.r, list.background.g, list.background.b, 1.0f};
  glClearNamedFramebufferfv(m.targets.accum_fbo.get(), GL_COLOR, 0, bg);
  for (const DrawLayer& layer : list.layers) {
    if (layer.opacity <= 0.0f) continue;
    m.geometry->run(layer, frame, m.targets);
    m.smoothing->run(layer, frame, m.targets, m.empty_vao.get());
    m.ao->run(layer, frame, m.targets, m.empty_vao.get());
    m.shading->run(frame, m.targets, m.empty_vao.get());
    m.halo->run(layer, frame, m.targets, m.empty_vao.get());
  }
  GLuint read_fbo = m.targets.accum_fbo.get();
  if (m.targets.scaled()) {
    glBlitNamedFramebuffer(m.targets.accum_fbo.get(), m.targets.output_fbo.get(), 0, 0, iw, ih, 0, 0, ow, oh,
                           GL_COLOR_BUFFER_BIT, GL_LINEAR);
    read_fbo = m.targets.output_fbo.get();
  }
  glFinish();
  timings_.gpu_ms = ms_since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  out.width = ow;
  out.height = oh;
  out.rgba.resize(std::size_t(ow) * oh * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, read_fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, ow, oh, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  timings_.readback_ms = ms_since(t1);
  timings_.build_ms = 0.0;
  gl::check_errors("Renderer::render");
  if (!m.last_debug_message.empty()) {
    const std::string msg = m.last_debug_message;
    m.last_debug_message.clear();
    throw RendererError("GL debug error: " + msg);
  }
}

}  // namespace synopset::renderer
