#pragma once

/// @file
/// The one way a test skips for what a machine may lack (an EGL display, OSMesa, a CPU with
/// AVX-512F): a developer's machine skips with the reason, CI (CI=true in the environment, as
/// `CI=true bash .ci/run` sets) fails the test with it, so nothing there passes unchecked.

#include <gtest/gtest.h>

#include <cstdlib>
#include <string_view>

namespace ddp::test {

/// Whether this run is CI's: the environment has CI=true.
inline bool UnderCi() {
  const char* ci = std::getenv("CI");
  return ci != nullptr && std::string_view(ci) == "true";
}

/// A skip here, a fatal failure under CI.
inline ::testing::TestPartResult::Type SkipOrFailKind() {
  return UnderCi() ? ::testing::TestPartResult::kFatalFailure : ::testing::TestPartResult::kSkip;
}

/// What a failure under CI says before the reason; nothing for a skip.
inline const char* SkipOrFailNote() { return UnderCi() ? "CI=true: a skip fails: " : ""; }

}  // namespace ddp::test

/// Like GTEST_SKIP(): streams the reason and returns from the test body; under CI (CI=true)
/// the test fails with that reason instead of skipping.
#define DDPLAN_SKIP_OR_FAIL()                                                     \
  return GTEST_MESSAGE_AT_(__FILE__, __LINE__, "", ::ddp::test::SkipOrFailKind()) \
         << ::ddp::test::SkipOrFailNote()
