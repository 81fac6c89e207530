#include "twin/render/hud.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "image_probe.h"
#include "twin/render/text_layer.h"

namespace ddp::twin::render {
namespace {

constexpr std::uint8_t kGrey = 77;  // the canvas under the HUD

HudFields Fields(StatusLevel level = StatusLevel::kOk, const std::string& status = "ok") {
  HudFields hud;
  hud.planner = "multi";
  hud.speed_mps = 1.5;
  hud.decision_time_s = 1.0;
  hud.reveal_time_s = 1.2;
  hud.status = status;
  hud.status_level = level;
  return hud;
}

std::vector<StFuture> Futures(int n) {
  std::vector<StFuture> f;
  for (int j = 0; j < n; ++j)
    f.push_back({"future_" + std::to_string(j), 1.0 / n, PaletteColour(j), {}});
  return f;
}

class HudTest : public ::testing::Test {
 protected:
  Image Drawn(const HudFields& hud, const std::vector<StFuture>& futures = {}, int w = 640,
              int h = 480, double t = 2.5) {
    Image image(w, h, kGrey, kGrey, kGrey);
    DrawHud(hud, futures, t, &fonts_, &image);
    return image;
  }
  Fonts fonts_;
};

TEST_F(HudTest, OneTranslucentBlockTopLeftAndTheRestUntouched) {
  const Image blank(640, 480, kGrey, kGrey, kGrey);
  const Image hud = Drawn(Fields(), Futures(2));
  const testing::Box box = testing::ChangedBox(hud, blank);
  EXPECT_LT(box.x0, 10);
  EXPECT_LT(box.y0, 10);
  EXPECT_LT(box.x1, 320);
  EXPECT_LT(box.y1, 240);
  // the block's corner is the background blended over the canvas: the scene shows through
  const std::uint8_t* corner = hud.At(box.x0 + 1, box.y0 + 1);
  EXPECT_LT(corner[0], kGrey);
  EXPECT_GT(corner[0], 20);
}

TEST_F(HudTest, TheBadgeHasTheColourOfTheStatusLevel) {
  // the badge is the only strongly coloured area: find its mean colour per level
  const auto mean_badge = [&](StatusLevel level, const char* status) {
    const Image image = Drawn(Fields(level, status));
    const testing::Box badge = testing::BoxOf(image, [](const std::uint8_t* p) {
      return std::abs(p[0] - p[1]) > 60 || std::abs(p[1] - p[2]) > 60;
    });
    return badge;
  };
  const Image ok = Drawn(Fields());
  const testing::Box green = mean_badge(StatusLevel::kOk, "ok");
  ASSERT_GT(green.count, 50);
  const std::uint8_t* g = ok.At(green.x0 + 1, green.y0 + 1);
  EXPECT_GT(g[1], g[0] + 40);  // green
  const Image fallback = Drawn(Fields(StatusLevel::kFallback, "fallback"));
  const testing::Box amber = mean_badge(StatusLevel::kFallback, "fallback");
  const std::uint8_t* a = fallback.At(amber.x0 + 1, amber.y0 + 1);
  EXPECT_GT(a[0], 200);
  EXPECT_GT(a[1], 120);
  EXPECT_LT(a[2], 60);
  EXPECT_GT(amber.x1 - amber.x0, green.x1 - green.x0);  // "FALLBACK" is longer than "OK"
}

TEST_F(HudTest, OnlyAnEmergencyFramesThePictureInRed) {
  for (const StatusLevel level :
       {StatusLevel::kOk, StatusLevel::kFallback, StatusLevel::kEmergency}) {
    const Image image = Drawn(Fields(level, "x"));
    const std::uint8_t* p = image.At(320, 478);  // bottom edge, far from the block
    const bool red = p[0] > 200 && p[1] < 30 && p[2] < 30;
    EXPECT_EQ(red, level == StatusLevel::kEmergency);
  }
}

TEST_F(HudTest, TextGrowsWithTheFrameAndStaysReadableInSmallOnes) {
  EXPECT_GE(TextPixels(240), 10);
  EXPECT_EQ(TextPixels(480), 15);
  const auto block = [&](int w, int h) {
    return testing::ChangedBox(Drawn(Fields(), Futures(2), w, h), Image(w, h, kGrey, kGrey, kGrey));
  };
  const testing::Box small = block(320, 240), mid = block(640, 480), large = block(1920, 1080);
  EXPECT_LT(small.y1 - small.y0, mid.y1 - mid.y0);
  EXPECT_LT(mid.y1 - mid.y0, large.y1 - large.y0);
  // readable at 320 x 240, not dominant at 1920 x 1080: under a quarter and a tenth
  EXPECT_LT((small.x1 - small.x0) * (small.y1 - small.y0), 320 * 240 / 4);
  EXPECT_LT((large.x1 - large.x0) * (large.y1 - large.y0), 1920 * 1080 / 10);
}

TEST_F(HudTest, TheLegendShowsEachFutureUpToItsLimit) {
  const auto height = [&](int futures) {
    const testing::Box b = testing::ChangedBox(Drawn(Fields(), Futures(futures)),
                                               Image(640, 480, kGrey, kGrey, kGrey));
    return b.y1 - b.y0;
  };
  const int line = fonts_.sans.LineHeight(TextPixels(480));
  EXPECT_EQ(height(1) - height(0), line);
  EXPECT_EQ(height(3) - height(1), 2 * line);
  // past the limit one "+N more" row stands for the rest
  EXPECT_EQ(height(kHudLegendRows + 3), height(kHudLegendRows + 1));
  EXPECT_EQ(height(kHudLegendRows + 1) - height(kHudLegendRows), line);
}

TEST_F(HudTest, TheTimeShownIsTheFramesOwnAndDrawingIsDeterministic) {
  const Image a = Drawn(Fields(), Futures(2), 640, 480, 2.5);
  EXPECT_EQ(a.rgb, Drawn(Fields(), Futures(2), 640, 480, 2.5).rgb);
  EXPECT_NE(a.rgb, Drawn(Fields(), Futures(2), 640, 480, 2.6).rgb);
}

}  // namespace
}  // namespace ddp::twin::render
