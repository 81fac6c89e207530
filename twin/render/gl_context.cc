#include "twin/render/gl_context.h"

#include <dlfcn.h>
#include <unistd.h>

#include <filesystem>
#include <mutex>
#include <optional>
#include <vector>

#include "twin/render/gl_plugin_abi.h"

namespace ddp::twin::render {
namespace {

// the process's one plugin; never unloaded (MuJoCo keeps pointers into the GL library)
struct LoadedPlugin {
  GlBackend backend;
  const DdplanGlPlugin* plugin;
};
std::mutex g_mutex;
std::optional<LoadedPlugin> g_loaded;
thread_local const GlContext* t_current = nullptr;

std::string LibraryName(GlBackend backend) {
  return std::string("libddplan_gl_") + ToString(backend) + ".so";
}

// where the plugin may be: beside the binary (<bin>/../lib), the build tree, the loader path
std::vector<std::string> Candidates(GlBackend backend) {
  const std::string name = LibraryName(backend);
  std::vector<std::string> paths;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) paths.push_back((exe.parent_path().parent_path() / "lib" / name).string());
#ifdef DDPLAN_GL_PLUGIN_DIR
  paths.push_back((std::filesystem::path(DDPLAN_GL_PLUGIN_DIR) / name).string());
#endif
  paths.push_back(name);
  return paths;
}

const DdplanGlPlugin* LoadPlugin(GlBackend backend) {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (g_loaded) {
    if (g_loaded->backend != backend) {
      throw GlUnavailable(std::string("GL backend ") + ToString(backend) +
                          " unavailable: this process already uses " + ToString(g_loaded->backend) +
                          " (EGL and OSMesa cannot share a process)");
    }
    return g_loaded->plugin;
  }
  std::string why;
  for (const std::string& path : Candidates(backend)) {
    // the plugin must exist as a file unless it is the bare name left to the loader
    if (path.find('/') != std::string::npos && !std::filesystem::exists(path)) continue;
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (handle == nullptr) {
      const char* e = dlerror();
      why = e ? e : "dlopen failed";
      continue;
    }
    auto entry = reinterpret_cast<DdplanGlPluginEntry>(dlsym(handle, DDPLAN_GL_PLUGIN_ENTRY));
    const DdplanGlPlugin* plugin = entry ? entry() : nullptr;
    if (plugin == nullptr || plugin->abi != DDPLAN_GL_PLUGIN_ABI) {
      why = path + ": not a GL plugin of this build";
      continue;
    }
    g_loaded = LoadedPlugin{backend, plugin};
    return plugin;
  }
  throw GlUnavailable(std::string("GL backend ") + ToString(backend) +
                      " unavailable: cannot load " + LibraryName(backend) + " (" + why + ")");
}

}  // namespace

const char* ToString(GlBackend backend) { return backend == GlBackend::kEgl ? "egl" : "osmesa"; }

GlBackend ParseGlBackend(std::string_view name) {
  if (name == "egl") return GlBackend::kEgl;
  if (name == "osmesa") return GlBackend::kOsmesa;
  throw std::invalid_argument("unknown GL backend '" + std::string(name) +
                              "' (expected egl or osmesa)");
}

GlContext::GlContext(GlBackend backend) : backend_(backend) {
  const DdplanGlPlugin* plugin = LoadPlugin(backend);
  char error[512] = "";
  context_ = plugin->create(error, sizeof error);
  if (context_ == nullptr) {
    throw GlUnavailable(std::string("GL backend ") + ToString(backend) + " unavailable: " + error);
  }
  plugin_ = plugin;
  description_ = plugin->describe(context_);
  t_current = this;
}

GlContext::~GlContext() {
  static_cast<const DdplanGlPlugin*>(plugin_)->destroy(context_);
  if (t_current == this) t_current = nullptr;
}

void GlContext::MakeCurrent() {
  if (t_current == this) return;
  if (!static_cast<const DdplanGlPlugin*>(plugin_)->make_current(context_)) {
    throw GlUnavailable(std::string("GL backend ") + ToString(backend_) +
                        ": cannot make the context current");
  }
  t_current = this;
}

std::string ProbeGl(GlBackend backend) {
  GlContext context(backend);
  return context.description();
}

}  // namespace ddp::twin::render

#if defined(__SANITIZE_ADDRESS__)
// Under ASan, Mesa's OSMesa leaks a few hundred bytes of framebuffer state per context
// (OSMesaMakeCurrent / OSMesaDestroyContext): not ours to fix, so every binary that renders
// suppresses exactly that module's leaks. LeakSanitizer calls this hook at start-up.
extern "C" __attribute__((visibility("default"), used)) const char* __lsan_default_suppressions() {
  return "leak:libOSMesa.so\n";
}
#endif
