#include "sim/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/gl.h>

#include <cstdlib>
#include <cstring>
#include <fmt/format.h>
#include <vector>

namespace followsim {

struct EglContext::Handles {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
};

namespace {

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    default: return fmt::format("EGL error 0x{:x}", e);
  }
}

bool hasExtension(const char* list, const char* name) {
  return list && std::strstr(list, name) != nullptr;
}

// Initializes `display` and creates a current desktop-GL context on it; returns "" or why not.
std::string startOn(EGLDisplay display, EGLContext* out) {
  if (display == EGL_NO_DISPLAY) return "no display";
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor))
    return "eglInitialize failed (" + eglErrorName(eglGetError()) + ")";
  if (!eglBindAPI(EGL_OPENGL_API)) return "desktop OpenGL is not available through EGL";
  const EGLint config_attribs[] = {EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
                                   EGL_DEPTH_SIZE, 24, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  eglChooseConfig(display, config_attribs, &config, 1, &count);
  // MuJoCo draws into its own framebuffer object, so no surface is needed: a config-less
  // context (EGL_KHR_no_config_context) is fine when no config matches.
  EGLContext context = eglCreateContext(display, count > 0 ? config : EGL_NO_CONFIG_KHR,
                                        EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT)
    return "eglCreateContext failed (" + eglErrorName(eglGetError()) + ")";
  if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context)) {
    std::string why = "eglMakeCurrent without a surface failed (" + eglErrorName(eglGetError()) + ")";
    eglDestroyContext(display, context);
    return why;
  }
  *out = context;
  return "";
}

}  // namespace

EglContext::EglContext() : handles_(std::make_unique<Handles>()) {
  const char* forced = std::getenv("FOLLOWSIM_EGL_PLATFORM");
  const std::string only = forced ? forced : "";
  if (!only.empty() && only != "device" && only != "surfaceless")
    throw EglError("FOLLOWSIM_EGL_PLATFORM must be 'device' or 'surfaceless', not '" + only + "'");

  const char* client_ext = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  std::vector<std::string> tried;

  auto attempt = [&](const std::string& name, EGLDisplay display) {
    EGLContext context = EGL_NO_CONTEXT;
    std::string why = startOn(display, &context);
    if (why.empty()) {
      handles_->display = display;
      handles_->context = context;
      platform_ = name;
      return true;
    }
    if (display != EGL_NO_DISPLAY) eglTerminate(display);
    tried.push_back(name + ": " + why);
    return false;
  };

  bool started = false;
  if (!get_platform_display) {
    tried.push_back("eglGetPlatformDisplayEXT is missing (EGL_EXT_platform_base)");
  } else {
    if (only.empty() || only == "device") {
      auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(
          eglGetProcAddress("eglQueryDevicesEXT"));
      auto query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
          eglGetProcAddress("eglQueryDeviceStringEXT"));
      EGLDeviceEXT devices[8];
      EGLint n = 0;
      if (!hasExtension(client_ext, "EGL_EXT_platform_device") || !query_devices ||
          !query_devices(8, devices, &n)) {
        tried.push_back("device: EGL_EXT_platform_device is not available");
      } else {
        int gpus = 0;
        for (EGLint i = 0; i < n && !started; ++i) {
          const char* ext = query_device_string ? query_device_string(devices[i], EGL_EXTENSIONS) : nullptr;
          // Mesa lists its software rasterizer as a device too; surfaceless serves it better.
          if (hasExtension(ext, "EGL_MESA_device_software")) continue;
          ++gpus;
          started = attempt(fmt::format("device {}", i),
                            get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr));
        }
        if (gpus == 0) tried.push_back("device: no GPU device found");
      }
    }
    if (!started && (only.empty() || only == "surfaceless")) {
      if (!hasExtension(client_ext, "EGL_MESA_platform_surfaceless"))
        tried.push_back("surfaceless: EGL_MESA_platform_surfaceless is not available (is libegl-mesa0 installed?)");
      else
        started = attempt("surfaceless", get_platform_display(EGL_PLATFORM_SURFACELESS_MESA,
                                                              EGL_DEFAULT_DISPLAY, nullptr));
    }
  }
  if (!started) {
    std::string msg = "cannot start an off-screen OpenGL context through EGL; tried:";
    for (const auto& t : tried) msg += "\n  " + t;
    throw EglError(msg);
  }
  if (platform_.rfind("device", 0) == 0) platform_ = "device";
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  renderer_ = renderer ? renderer : "unknown";
}

EglContext::~EglContext() {
  if (handles_->display == EGL_NO_DISPLAY) return;
  eglMakeCurrent(handles_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(handles_->display, handles_->context);
  eglTerminate(handles_->display);
}

}  // namespace followsim

namespace followsim {
EglContext& processEglContext() {
  static std::unique_ptr<EglContext> context;
  if (!context) context = std::make_unique<EglContext>();
  return *context;
}
}  // namespace followsim
