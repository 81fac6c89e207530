#pragma once

// One EGL context per test process, shared by the GL tests; a test skips (with the reason)
// only where no EGL display exists at all, and fails there under CI (tests/skip_or_fail.h).

#include <gtest/gtest.h>

#include <string>

#include "tests/skip_or_fail.h"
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

// skips the test where this machine has no EGL display (fails it under CI)
// (gl names the variable it declares: it cannot be parenthesised there)
#define DDPLAN_REQUIRE_EGL(gl)                                                  \
  std::string gl##_why;                                                         \
  ::ddp::twin::render::GlContext* gl = /* NOLINT(bugprone-macro-parentheses) */ \
      testing::SharedEgl(&gl##_why);                                            \
  if ((gl) == nullptr) DDPLAN_SKIP_OR_FAIL() << "no EGL display on this machine: " << gl##_why
