#pragma once
// Headless EGL display + OpenGL 4.5 core context, made current on the creating thread.
#include <memory>
#include <string>

#include "synopset/renderer/renderer.hpp"

namespace synopset::renderer::gl {

class EglContext {
 public:
  /// Tries the platforms `platform` allows (see EglPlatform); throws RendererError listing every
  /// attempt and why it failed.
  static std::unique_ptr<EglContext> create(EglPlatform platform, bool debug);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Makes the context current on the calling thread (cheap when it already is).
  void make_current() const;
  /// "device" or "surfaceless", and the device's name when known.
  const std::string& platform_name() const { return platform_name_; }

 private:
  EglContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string platform_name_;
};

/// Parses SYNOPSET_EGL_PLATFORM (auto|device|surfaceless); `fallback` when unset; throws
/// RendererError for any other value.
EglPlatform platform_from_environment(EglPlatform fallback);

}  // namespace synopset::renderer::gl
