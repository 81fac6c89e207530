#include "twin/render/gl_context.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "gl_test_support.h"
#include "tests/skip_or_fail.h"
#include "tests/spawn_program.h"

namespace ddp::twin::render {
namespace {

namespace fs = std::filesystem;

std::vector<char> ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(GlContextTest, ParsesBackendNames) {
  EXPECT_EQ(ParseGlBackend("egl"), GlBackend::kEgl);
  EXPECT_EQ(ParseGlBackend("osmesa"), GlBackend::kOsmesa);
  EXPECT_STREQ(ToString(GlBackend::kOsmesa), "osmesa");
  try {
    ParseGlBackend("glx");
    FAIL() << "glx parsed";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("glx"), std::string::npos);
  }
}

TEST(GlContextTest, EglNeedsNoEnvironmentVariable) {
  DDPLAN_REQUIRE_EGL(gl);
  EXPECT_EQ(std::getenv("EGL_PLATFORM"), nullptr) << "the test must not rely on EGL_PLATFORM";
  EXPECT_NE(gl->description().find("EGL"), std::string::npos) << gl->description();
}

TEST(GlContextTest, AProcessUsesOneBackend) {
  DDPLAN_REQUIRE_EGL(gl);
  try {
    GlContext other(GlBackend::kOsmesa);
    FAIL() << "OSMesa loaded beside EGL";
  } catch (const GlUnavailable& e) {
    EXPECT_NE(std::string(e.what()).find("already uses egl"), std::string::npos) << e.what();
  }
  GlContext second(GlBackend::kEgl);  // more contexts of the same backend are fine
  gl->MakeCurrent();
}

// each backend in its own process (render_probe), the same frame byte for byte
TEST(GlContextTest, OsmesaRendersTheSameFrameAsEgl) {
  const fs::path dir = fs::path(::testing::TempDir()) / "gl_context_test";
  fs::create_directories(dir);
  const std::string probe = DDPLAN_RENDER_PROBE;
  const fs::path egl = dir / "egl.rgb", osmesa = dir / "osmesa.rgb";
  const int egl_rc = ddp::test::RunProgram({probe, "--gl", "egl", egl.string()});
  if (egl_rc == 3) DDPLAN_SKIP_OR_FAIL() << "no EGL display on this machine";
  ASSERT_EQ(egl_rc, 0);
  ASSERT_EQ(ddp::test::RunProgram({probe, "--gl", "osmesa", osmesa.string()}), 0);
  const std::vector<char> a = ReadAll(egl), b = ReadAll(osmesa);
  ASSERT_EQ(a.size(), 3u * 640 * 480);
  EXPECT_TRUE(a == b) << "EGL and OSMesa frames differ";
}

}  // namespace
}  // namespace ddp::twin::render
