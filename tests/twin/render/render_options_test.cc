#include "twin/render/render_options.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace ddp::twin::render {
namespace {

template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(RenderOptionsTest, ParsesSizes) {
  const FrameSize s = ParseFrameSize("1280x720");
  EXPECT_EQ(s.width, 1280);
  EXPECT_EQ(s.height, 720);
  for (const char* bad : {"640", "640x", "x480", "641x480", "640x481", "8x8", "640x480x3",
                          "-640x480", "640 x480", "99999x480"}) {
    EXPECT_EQ(ErrorOf([&] { ParseFrameSize(bad); }).rfind("--size: ", 0), 0u) << bad;
  }
}

TEST(RenderOptionsTest, ParsesOverlayLists) {
  EXPECT_EQ(ToString(ParseOverlays("all")), "all");
  EXPECT_EQ(ToString(ParseOverlays("none")), "none");
  const OverlaySet s = ParseOverlays("hud,paths");
  EXPECT_TRUE(s.hud && s.paths && !s.st && !s.speed);
  EXPECT_EQ(ToString(s), "hud,paths");
  EXPECT_EQ(ToString(ParseOverlays("hud,st,paths,speed")), "all");
  for (const char* bad : {"", "hud,", ",hud", "hud,,st", "map", "all,hud"}) {
    EXPECT_EQ(ErrorOf([&] { ParseOverlays(bad); }).rfind("--overlay: ", 0), 0u) << bad;
  }
}

TEST(RenderOptionsTest, ParsesCamerasAndQualities) {
  EXPECT_EQ(ParseCameraMode("side"), CameraMode::kSide);
  EXPECT_STREQ(ToString(ParseCameraMode("top")), "top");
  EXPECT_NE(ErrorOf([] { ParseCameraMode("orbit"); }).find("orbit"), std::string::npos);
  EXPECT_EQ(ParseQuality("pretty"), Quality::kPretty);
  EXPECT_EQ(ErrorOf([] { ParseQuality("ultra"); }).rfind("--quality: ", 0), 0u);
}

}  // namespace
}  // namespace ddp::twin::render
