// The OSMesa backend plugin: Mesa's off-screen software GL, no display of any kind. Links
// libOSMesa only (never together with libEGL, see gl_plugin_abi.h).

#include <GL/osmesa.h>

#include <cstdio>
#include <string>
#include <vector>

#include "twin/render/gl_plugin_abi.h"

namespace {

// MuJoCo draws into its own framebuffer object; the default buffer only has to exist
constexpr int kBufferSize = 64;

struct OsmesaContext {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer;
  std::string description;
};

void* Create(char* error, int error_size) {
  // compatibility profile: MuJoCo 2.2's renderer is fixed-function GL
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context == nullptr) {
    std::snprintf(error, static_cast<size_t>(error_size),
                  "OSMesaCreateContextAttribs failed (RGBA, depth 24, stencil 8, compat)");
    return nullptr;
  }
  auto* ctx =
      new OsmesaContext{context, std::vector<unsigned char>(4 * kBufferSize * kBufferSize), ""};
  if (!OSMesaMakeCurrent(context, ctx->buffer.data(), GL_UNSIGNED_BYTE, kBufferSize, kBufferSize)) {
    OSMesaDestroyContext(context);
    delete ctx;
    std::snprintf(error, static_cast<size_t>(error_size), "OSMesaMakeCurrent failed");
    return nullptr;
  }
  ctx->description = "OSMesa";
  const GLubyte* renderer = glGetString(GL_RENDERER);
  if (renderer != nullptr) {
    ctx->description += " (" + std::string(reinterpret_cast<const char*>(renderer)) + ")";
  }
  return ctx;
}

int MakeCurrent(void* context) {
  auto* ctx = static_cast<OsmesaContext*>(context);
  return OSMesaMakeCurrent(ctx->context, ctx->buffer.data(), GL_UNSIGNED_BYTE, kBufferSize,
                           kBufferSize) == GL_TRUE;
}

const char* Describe(void* context) {
  return static_cast<OsmesaContext*>(context)->description.c_str();
}

void Destroy(void* context) {
  auto* ctx = static_cast<OsmesaContext*>(context);
  OSMesaDestroyContext(ctx->context);
  delete ctx;
}

constexpr DdplanGlPlugin kPlugin = {DDPLAN_GL_PLUGIN_ABI, "osmesa", Create,
                                    MakeCurrent,          Describe, Destroy};

}  // namespace

extern "C" __attribute__((visibility("default"))) const DdplanGlPlugin* ddplan_gl_plugin() {
  return &kPlugin;
}
