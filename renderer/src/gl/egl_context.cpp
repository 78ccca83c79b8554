#include "gl/egl_context.hpp"

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <vector>

#include <EGL/egl.h>
#include <EGL/eglext.h>

namespace synopset::renderer::gl {
namespace {

const char* egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
      return "EGL_BAD_SURFACE";
    default:
      return "EGL error";
  }
}

std::string last_error(const char* call) {
  return std::string(call) + " failed: " + egl_error_name(eglGetError());
}

/// EGL displays are per-process singletons: terminate one only when its last user is gone.
std::mutex g_display_mutex;
std::map<EGLDisplay, int> g_display_users;

void retain_display(EGLDisplay d) {
  std::lock_guard lock(g_display_mutex);
  ++g_display_users[d];
}
void release_display(EGLDisplay d) {
  std::lock_guard lock(g_display_mutex);
  if (--g_display_users[d] == 0) {
    g_display_users.erase(d);
    eglTerminate(d);
  }
}

bool has_extension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

struct Attempt {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  std::string error;
};

/// Initialises `display` and creates a current 4.5 core context on it.
Attempt try_display(EGLDisplay display, bool debug) {
  Attempt a;
  if (display == EGL_NO_DISPLAY)
    return {EGL_NO_DISPLAY, EGL_NO_CONTEXT, last_error("eglGetPlatformDisplayEXT")};
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor))
    return {EGL_NO_DISPLAY, EGL_NO_CONTEXT, last_error("eglInitialize")};
  retain_display(display);
  auto fail = [&](std::string why) {
    release_display(display);
    return Attempt{EGL_NO_DISPLAY, EGL_NO_CONTEXT, std::move(why)};
  };
  if (!eglBindAPI(EGL_OPENGL_API)) return fail(last_error("eglBindAPI(EGL_OPENGL_API)"));
  const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &count) || count == 0) {
    // Some drivers want a pbuffer-capable config even for surfaceless contexts.
    const EGLint pbuffer_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                      EGL_NONE};
    if (!eglChooseConfig(display, pbuffer_attribs, &config, 1, &count) || count == 0)
      return fail("eglChooseConfig found no OpenGL config");
  }
  const EGLint ctx_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                4,
                                EGL_CONTEXT_MINOR_VERSION,
                                5,
                                EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                EGL_CONTEXT_OPENGL_DEBUG,
                                debug ? EGL_TRUE : EGL_FALSE,
                                EGL_NONE};
  EGLContext ctx = eglCreateContext(display, config, EGL_NO_CONTEXT, ctx_attribs);
  if (ctx == EGL_NO_CONTEXT) return fail(last_error("eglCreateContext(OpenGL 4.5 core)"));
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx)) {
    const std::string why = last_error("eglMakeCurrent without a surface");
    eglDestroyContext(display, ctx);
    return fail(why);
  }
  a.display = display;
  a.context = ctx;
  return a;
}

}  // namespace

EglPlatform platform_from_environment(EglPlatform fallback) {
  const char* v = std::getenv("SYNOPSET_EGL_PLATFORM");
  if (v == nullptr || *v == '\0') return fallback;
  const std::string s(v);
  if (s == "auto") return EglPlatform::automatic;
  if (s == "device") return EglPlatform::device;
  if (s == "surfaceless") return EglPlatform::surfaceless;
  throw RendererError("SYNOPSET_EGL_PLATFORM must be auto, device or surfaceless, got '" + s + "'");
}

std::unique_ptr<EglContext> EglContext::create(EglPlatform platform, bool debug) {
  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  std::vector<std::string> errors;
  std::unique_ptr<EglContext> out(new EglContext);
  auto accept = [&](const Attempt& a, std::string name) {
    out->display_ = a.display;
    out->context_ = a.context;
    out->platform_name_ = std::move(name);
    return std::move(out);
  };
  if (get_platform_display == nullptr) errors.push_back("eglGetPlatformDisplayEXT is not available");

  if (platform != EglPlatform::surfaceless && get_platform_display != nullptr) {
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto query_string =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
    EGLint n = 0;
    EGLDeviceEXT devices[16];
    if (!has_extension(client_ext, "EGL_EXT_platform_device") || query_devices == nullptr) {
      errors.push_back("device platform: EGL_EXT_platform_device is not supported");
    } else if (!query_devices(16, devices, &n) || n == 0) {
      errors.push_back("device platform: eglQueryDevicesEXT found no device");
    }
    for (EGLint i = 0; i < n; ++i) {
      const char* ext = query_string ? query_string(devices[i], EGL_EXTENSIONS) : nullptr;
      const std::string label = "device " + std::to_string(i) + " (" + (ext ? ext : "no extensions") + ")";
      Attempt a = try_display(get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), debug);
      if (a.context != EGL_NO_CONTEXT) return accept(a, "device " + std::to_string(i));
      errors.push_back(label + ": " + a.error);
    }
  }
  if (platform != EglPlatform::device && get_platform_display != nullptr) {
    if (!has_extension(client_ext, "EGL_MESA_platform_surfaceless")) {
      errors.push_back("surfaceless platform: EGL_MESA_platform_surfaceless is not supported");
    } else {
      Attempt a = try_display(
          get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr), debug);
      if (a.context != EGL_NO_CONTEXT) return accept(a, "surfaceless");
      errors.push_back("surfaceless platform: " + a.error);
    }
  }
  std::string msg = "no EGL device could create an OpenGL 4.5 core context:";
  for (const auto& e : errors) msg += " [" + e + "]";
  throw RendererError(msg);
}

void EglContext::make_current() const {
  if (eglGetCurrentContext() != context_)
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw RendererError(last_error("eglMakeCurrent"));
}

EglContext::~EglContext() {
  if (context_ != nullptr) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
    release_display(display_);
    eglReleaseThread();
  }
}

}  // namespace synopset::renderer::gl
