#pragma once

// One EGL context per test process, shared by the GL tests; a test skips (with the reason)
// only where no EGL display exists at all.

#include <gtest/gtest.h>

#include <string>

#include "twin/render/gl_context.h"

namespace ddp::twin::render::testing {

// the process's EGL context, or null with the reason it could not be made. Never destroyed:
// Mesa's EGL tears its displays down in its own exit handler, and a context released after
// that (by a static destructor) is a double free.
inline GlContext* SharedEgl(std::string* why) {
  static GlContext* context = nullptr;
  static std::string reason;
  static bool tried = false;
  if (!tried) {
    tried = true;
    try {
      context = new GlContext(GlBackend::kEgl);
    } catch (const GlUnavailable& e) {
      reason = e.what();
    }
  }
  *why = reason;
  return context;
}

}  // namespace ddp::twin::render::testing

// skips the test where this machine has no EGL display
#define DDPLAN_REQUIRE_EGL(gl)                                        \
  std::string gl##_why;                                               \
  ::ddp::twin::render::GlContext* gl = testing::SharedEgl(&gl##_why); \
  if (gl == nullptr) GTEST_SKIP() << "no EGL display on this machine: " << gl##_why
