#pragma once

// One EGL context per test process, shared by the GL tests; a test skips (with the reason)
// only where no EGL display exists at all.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "twin/render/gl_context.h"

namespace ddp::twin::render::testing {

// the process's EGL context, or null with the reason it could not be made
inline GlContext* SharedEgl(std::string* why) {
  static std::unique_ptr<GlContext> context;
  static std::string reason;
  static bool tried = false;
  if (!tried) {
    tried = true;
    try {
      context = std::make_unique<GlContext>(GlBackend::kEgl);
    } catch (const GlUnavailable& e) {
      reason = e.what();
    }
  }
  *why = reason;
  return context.get();
}

}  // namespace ddp::twin::render::testing

// skips the test where this machine has no EGL display
#define DDPLAN_REQUIRE_EGL(gl)                                        \
  std::string gl##_why;                                               \
  ::ddp::twin::render::GlContext* gl = testing::SharedEgl(&gl##_why); \
  if (gl == nullptr) GTEST_SKIP() << "no EGL display on this machine: " << gl##_why
