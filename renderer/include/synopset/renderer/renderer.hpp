#pragma once
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "synopset/renderer/draw_list.hpp"
#include "synopset/renderer/image.hpp"
#include "synopset/renderer/scene.hpp"

namespace synopset::renderer {

/// Which headless EGL platform to use. `automatic` tries the device platform
/// (EGL_EXT_platform_device: the first device that creates an OpenGL 4.5 core context, e.g. an
/// NVIDIA GPU) and falls back to Mesa's surfaceless platform (llvmpipe). The environment variable
/// SYNOPSET_EGL_PLATFORM=device|surfaceless|auto overrides `automatic`.
enum class EglPlatform { automatic, device, surfaceless };

struct RendererOptions {
  EglPlatform platform = EglPlatform::automatic;
  bool debug = false;  ///< KHR_debug synchronous output; GL errors then throw from render()
  /// false: geometry, shading and compositing only, without ambient occlusion, the normal filter and
  /// the halo — the benchmarks' baseline for what post-processing costs. Not for users' images.
  bool post_processing = true;
};

/// The renderer could not start or a GL call failed. what() says what failed, e.g.
/// "no EGL device could create an OpenGL 4.5 core context: ...".
class RendererError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Milliseconds spent in the last render()/render_draw_list() (build = pure geometry, gpu = draw and
/// post-processing until finished, readback = glReadPixels).
struct RenderTimings {
  double build_ms = 0.0;
  double gpu_ms = 0.0;
  double readback_ms = 0.0;
};

/// What the GPU drew in the last render, counted by GL_PRIMITIVES_GENERATED queries: impostor spheres
/// (two triangles each) and mesh triangles (All-NT).
struct RenderCounts {
  std::uint64_t sphere_instances = 0;
  std::uint64_t mesh_triangles = 0;
};

/// Headless OpenGL 4.5 renderer: owns an EGL context, an offscreen framebuffer chain and the GL
/// objects of the passes. THREAD-AFFINE: create it, call it and destroy it on one thread (the server's
/// render thread); the EGL context stays current on that thread. Not copyable.
class Renderer {
 public:
  /// Creates the EGL display and context. Throws RendererError naming what failed.
  static std::unique_ptr<Renderer> create(const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Builds the draw list for `scene` (see representation.hpp) and renders it; the image has
  /// scene.width x scene.height pixels, bottom-up RGBA. Storage of `out` is reused.
  void render(const Scene& scene, Image& out);
  Image render(const Scene& scene);
  /// Renders a prepared draw list at its view's size, with the given quality.
  void render_draw_list(const DrawList& list, Quality quality, Image& out);

  const RenderTimings& last_timings() const { return timings_; }
  const RenderCounts& last_counts() const { return counts_; }
  /// "EGL platform: device|surfaceless, GL_RENDERER, GL_VERSION".
  std::string description() const;
  /// GL errors and KHR_debug errors seen so far (0 in a healthy run).
  int gl_error_count() const;
  /// GL objects (buffers, textures, framebuffers, programs, vertex arrays) currently alive.
  int live_gl_objects() const;

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
  RenderTimings timings_;
  RenderCounts counts_;
};

}  // namespace synopset::renderer
