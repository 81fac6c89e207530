#pragma once

/// @file
/// A headless OpenGL context for MuJoCo's renderer. The GL platform lives in a plugin loaded
/// at run time (gl_plugin_abi.h), so a binary offers `--gl egl|osmesa` without linking
/// libEGL or libOSMesa itself, and a run that renders nothing never loads GL at all.

#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ddp::twin::render {

/// The GL platforms: EGL (a GPU's EGL device, else Mesa surfaceless) or OSMesa (software).
enum class GlBackend { kEgl, kOsmesa };

/// "egl" or "osmesa".
const char* ToString(GlBackend backend);

/// Parses "egl" or "osmesa"; throws std::invalid_argument naming the value otherwise.
GlBackend ParseGlBackend(std::string_view name);

/// No GL context can be had: the one-line message says which backend and why.
class GlUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An OpenGL context current on the thread that made it. A process uses one backend: the
/// first context loads its plugin, and asking for the other backend later throws
/// GlUnavailable (MuJoCo binds its GL functions to the platform it finds first).
/// Not copyable or movable (MuJoCo's contexts refer to it). Destroy it before main returns
/// (not from a static destructor): Mesa's EGL releases its displays in its own exit handler.
class GlContext final {
 public:
  /// Loads the backend's plugin (once per process), creates a context and makes it current.
  /// Throws GlUnavailable when the plugin cannot be loaded or no context can be made.
  explicit GlContext(GlBackend backend = GlBackend::kEgl);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  /// Makes this context current on the calling thread (a no-op when it already is, as
  /// tracked by this class). Throws GlUnavailable if the platform refuses.
  void MakeCurrent();

  GlBackend backend() const { return backend_; }
  /// Display, device and GL renderer, e.g. "EGL Mesa surfaceless (EGL 1.5, llvmpipe ...)".
  const std::string& description() const { return description_; }

 private:
  GlBackend backend_;
  const void* plugin_ = nullptr;  // const DdplanGlPlugin*
  void* context_ = nullptr;
  std::string description_;
};

/// Makes and drops a context: the description on success; throws GlUnavailable otherwise.
/// For a CLI to fail before a run starts rather than after it.
std::string ProbeGl(GlBackend backend);

}  // namespace ddp::twin::render
