// The EGL backend plugin: a GPU's EGL device where there is one, else Mesa's surfaceless
// platform; neither needs an environment variable or a window system. Links libEGL only.

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "twin/render/gl_plugin_abi.h"

namespace {

constexpr unsigned kGlRenderer = 0x1F01;  // GL_RENDERER, without including GL headers
using GetStringFn = const unsigned char* (*)(unsigned);

struct EglContext {
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLContext context = EGL_NO_CONTEXT;
  std::string description;
};

// Displays stay initialised for the life of the process, never eglTerminate'd: a display is
// a per-process singleton shared by every context on it, initialising it again reloads Mesa's
// driver (once per clip in a sweep), and Mesa's eglTerminate leaks inside the driver it then
// unloads (LeakSanitizer reports it as an unknown module). Mesa's exit handler releases it.
bool HasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  }
  return false;
}

// initialises a display and makes a context current on it with no surface; "" on success
std::string TryDisplay(EGLDisplay display, EglContext* out) {
  if (display == EGL_NO_DISPLAY) return "no display";
  EGLint major = 0, minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) return "eglInitialize failed";
  // MuJoCo renders into its own framebuffer object: the config only needs to exist
  const EGLint attributes[] = {EGL_RED_SIZE,
                               8,
                               EGL_GREEN_SIZE,
                               8,
                               EGL_BLUE_SIZE,
                               8,
                               EGL_ALPHA_SIZE,
                               8,
                               EGL_DEPTH_SIZE,
                               24,
                               EGL_STENCIL_SIZE,
                               8,
                               EGL_SURFACE_TYPE,
                               EGL_PBUFFER_BIT,
                               EGL_RENDERABLE_TYPE,
                               EGL_OPENGL_BIT,
                               EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (eglChooseConfig(display, attributes, &config, 1, &count) != EGL_TRUE || count < 1) {
    return "no RGBA8 / depth 24 / stencil 8 OpenGL config";
  }
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    return "eglBindAPI(EGL_OPENGL_API) failed";
  }
  // no attributes: the highest compatibility-profile version, which MuJoCo's fixed-function
  // renderer needs
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) {
    return "eglCreateContext failed";
  }
  if (eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context) != EGL_TRUE) {
    eglDestroyContext(display, context);
    return "eglMakeCurrent without a surface failed";
  }
  out->display = display;
  out->context = context;
  char version[64];
  std::snprintf(version, sizeof version, "EGL %d.%d", major, minor);
  out->description = version;
  auto get_string = reinterpret_cast<GetStringFn>(eglGetProcAddress("glGetString"));
  const unsigned char* renderer = get_string ? get_string(kGlRenderer) : nullptr;
  if (renderer != nullptr) {
    out->description += ", ";
    out->description += reinterpret_cast<const char*>(renderer);
  }
  return "";
}

// the first EGL device that is not Mesa's software device; "" on success
std::string TryGpuDevice(const char* client_extensions, EglContext* out) {
  if (!HasExtension(client_extensions, "EGL_EXT_device_enumeration") ||
      !HasExtension(client_extensions, "EGL_EXT_platform_device")) {
    return "no EGL device enumeration";
  }
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
  auto query_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
      eglGetProcAddress("eglQueryDeviceStringEXT"));
  auto platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (!query_devices || !query_string || !platform_display) return "no EGL device functions";
  EGLint count = 0;
  if (query_devices(0, nullptr, &count) != EGL_TRUE || count < 1) return "no EGL devices";
  std::vector<EGLDeviceEXT> devices(count);
  query_devices(count, devices.data(), &count);
  std::string why = "only a software EGL device";
  for (EGLint i = 0; i < count; ++i) {
    // a software device is what the surfaceless platform gives anyway
    if (HasExtension(query_string(devices[i], EGL_EXTENSIONS), "EGL_MESA_device_software")) {
      continue;
    }
    why = TryDisplay(platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr), out);
    if (why.empty()) {
      out->description = "EGL device " + std::to_string(i) + " (" + out->description + ")";
      return "";
    }
  }
  return why;
}

void* Create(char* error, int error_size) {
  auto* ctx = new EglContext;
  // client extensions need EGL 1.5 or EGL_EXT_client_extensions; NULL means neither
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  const std::string gpu_why = TryGpuDevice(client, ctx);
  if (gpu_why.empty()) return ctx;
  std::string why = "no GPU EGL device (" + gpu_why + ")";
  if (HasExtension(client, "EGL_MESA_platform_surfaceless")) {
    auto platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
    const std::string mesa_why = platform_display
                                     ? TryDisplay(platform_display(EGL_PLATFORM_SURFACELESS_MESA,
                                                                   EGL_DEFAULT_DISPLAY, nullptr),
                                                  ctx)
                                     : "no eglGetPlatformDisplayEXT";
    if (mesa_why.empty()) {
      ctx->description = "EGL Mesa surfaceless (" + ctx->description + ")";
      return ctx;
    }
    why += " and Mesa surfaceless failed (" + mesa_why + ")";
  } else {
    why += " and no Mesa surfaceless platform";
  }
  delete ctx;
  std::snprintf(error, static_cast<size_t>(error_size), "%s", why.c_str());
  return nullptr;
}

int MakeCurrent(void* context) {
  auto* ctx = static_cast<EglContext*>(context);
  return eglMakeCurrent(ctx->display, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx->context) == EGL_TRUE;
}

const char* Describe(void* context) {
  return static_cast<EglContext*>(context)->description.c_str();
}

void Destroy(void* context) {
  auto* ctx = static_cast<EglContext*>(context);
  if (eglGetCurrentContext() == ctx->context) {
    eglMakeCurrent(ctx->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  eglDestroyContext(ctx->display, ctx->context);
  delete ctx;
}

constexpr DdplanGlPlugin kPlugin = {DDPLAN_GL_PLUGIN_ABI, "egl",    Create,
                                    MakeCurrent,          Describe, Destroy};

}  // namespace

extern "C" __attribute__((visibility("default"))) const DdplanGlPlugin* ddplan_gl_plugin() {
  return &kPlugin;
}
