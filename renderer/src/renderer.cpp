#include "synopset/renderer/renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <glm/glm.hpp>

#include "gl/egl_context.hpp"
#include "gl/gl_objects.hpp"
#include "layer_rect.hpp"
#include "passes/passes.hpp"
#include "representation.hpp"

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
  std::unique_ptr<passes::AntiAliasPass> anti_alias;
  passes::RenderTargets targets;
  bool post_processing = true;
  gl::VertexArray empty_vao;

  ~Impl() {
    if (egl) egl->make_current();
    empty_vao = gl::VertexArray();
    targets = passes::RenderTargets();
    anti_alias.reset(), halo.reset(), shading.reset(), ao.reset(), smoothing.reset(), geometry.reset();
  }
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

std::unique_ptr<Renderer> Renderer::create(const RendererOptions& options) {
#if defined(__GLIBC__)
  // llvmpipe allocates and frees megabytes per draw (vertex buffers, scene bins). With glibc's dynamic
  // thresholds a process could fall into returning that memory to the kernel after every frame and
  // faulting it in again: All-NT at 768 nt took 5 ms of CPU for its meshes in one run and 25 ms in the
  // next. Fixed thresholds keep blocks up to 16 MiB in the heap and 32 MiB of free heap mapped.
  static const bool tuned = [] {
    mallopt(M_MMAP_THRESHOLD, 16 << 20);
    mallopt(M_TRIM_THRESHOLD, 32 << 20);
    return true;
  }();
  (void)tuned;
#endif
  auto impl = std::make_unique<Impl>();
  const EglPlatform platform = gl::platform_from_environment(options.platform);
  impl->egl = gl::EglContext::create(platform, options.debug);
  impl->post_processing = options.post_processing;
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
  impl->anti_alias = std::make_unique<passes::AntiAliasPass>();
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
  frame.post_processing = m.post_processing;
  if (!m.post_processing) frame.quality.smoothing_radius_px = 0;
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
  static const bool pass_timing = std::getenv("SYNOPSET_PASS_TIMING") != nullptr;
  auto mark = [&](const char* what) {
    if (!pass_timing) return;
    static auto last = std::chrono::steady_clock::now();
    glFinish();
    std::fprintf(stderr, "  %-10s %7.2f ms\n", what, ms_since(last));
    last = std::chrono::steady_clock::now();
  };
  mark("start");
  m.geometry->begin_frame();
  // Internal pixels any layer drew (x0, y0, x1, y1): outside them accum is the background.
  glm::ivec4 drawn(iw, ih, 0, 0);
  for (const DrawLayer& layer : list.layers) {
    if (layer.opacity <= 0.0f) continue;
    const glm::ivec4 r = layer_rect(layer, view, 2.0f);
    if (r.z <= r.x || r.w <= r.y) continue;
    m.geometry->run(layer, frame, m.targets);
    if (pass_timing)
      std::fprintf(stderr, "  %zu spheres, %zu chains\n", layer.spheres.size(), layer.chains.size());
    mark("geometry");
    // Post-processing touches only the pixels the layer can cover (levels 1-3 cover little).
    const int x0 = int(std::floor(float(r.x) * frame.scale)), y0 = int(std::floor(float(r.y) * frame.scale));
    const int x1 = std::min(iw, int(std::ceil(float(r.z) * frame.scale)) + 1);
    const int y1 = std::min(ih, int(std::ceil(float(r.w) * frame.scale)) + 1);
    drawn = {std::min(drawn.x, x0), std::min(drawn.y, y0), std::max(drawn.z, x1), std::max(drawn.w, y1)};
    glEnable(GL_SCISSOR_TEST);
    glScissor(x0, y0, x1 - x0, y1 - y0);
    if (frame.quality.smoothing_radius_px > 0) {
      m.smoothing->run(layer, frame, m.targets, m.empty_vao.get());
      mark("smoothing");
    }
    if (m.post_processing) {
      m.ao->run(layer, frame, m.targets, m.empty_vao.get());
    } else {
      const std::uint8_t unoccluded = 255;
      glClearTexImage(m.targets.ao.get(), 0, GL_RED, GL_UNSIGNED_BYTE, &unoccluded);
    }
    mark("ao");
    m.shading->run(frame, m.targets, m.empty_vao.get());
    mark("shading");
    m.halo->run(layer, m.targets, m.empty_vao.get());
    mark("halo");
    glDisable(GL_SCISSOR_TEST);
  }
  // FXAA leaves a pixel as it is when it and its diagonal neighbours have one colour: outside the drawn
  // rectangle grown by a pixel its output is the background, so only that rectangle is filtered.
  glClearNamedFramebufferfv(m.targets.aa_fbo.get(), GL_COLOR, 0, bg);
  const glm::ivec4 aa_rect(std::max(drawn.x - 1, 0), std::max(drawn.y - 1, 0), std::min(drawn.z + 1, iw),
                           std::min(drawn.w + 1, ih));
  if (aa_rect.z > aa_rect.x && aa_rect.w > aa_rect.y) {
    glEnable(GL_SCISSOR_TEST);
    glScissor(aa_rect.x, aa_rect.y, aa_rect.z - aa_rect.x, aa_rect.w - aa_rect.y);
    m.anti_alias->run(m.targets, m.empty_vao.get());
    glDisable(GL_SCISSOR_TEST);
  }
  mark("aa");
  GLuint read_fbo = m.targets.aa_fbo.get();
  if (m.targets.scaled()) {
    glBlitNamedFramebuffer(m.targets.aa_fbo.get(), m.targets.output_fbo.get(), 0, 0, iw, ih, 0, 0, ow, oh,
                           GL_COLOR_BUFFER_BIT, GL_LINEAR);
    read_fbo = m.targets.output_fbo.get();
  }
  glFinish();
  timings_.gpu_ms = ms_since(t0);
  const auto primitives = m.geometry->primitives_generated();
  counts_.sphere_instances = primitives[0] / 2;
  counts_.mesh_triangles = primitives[1];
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
