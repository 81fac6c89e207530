#include "twin/render/hud.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>
#include <tuple>
#include <utility>

#include "gl_canvas.h"
#include "gl_test_support.h"
#include "image_probe.h"

namespace ddp::twin::render {
namespace {

constexpr float kGrey = 0.3f;  // the canvas under the HUD

// a colour of alpha a over the grey canvas, in bytes
int Over(float c, float a) {
  return static_cast<int>(std::lround(255.0f * (a * c + (1 - a) * kGrey)));
}

HudFields Fields(StatusLevel level = StatusLevel::kOk, const std::string& status = "ok") {
  HudFields hud;
  hud.scenario = "crossing";
  hud.planner = "multi";
  hud.speed_mps = 1.5;
  hud.decision_time_s = 1.0;
  hud.status = status;
  hud.status_level = level;
  return hud;
}

class HudTest : public ::testing::Test {
 protected:
  // the HUD at time t on a fresh grey w x h canvas
  Image Drawn(GlContext& gl, const HudFields& hud, double t = 2.5, int w = 640, int h = 480) {
    testing::GlCanvas canvas(gl, w, h, {kGrey, kGrey, kGrey, 1.0f});
    DrawHud(hud, t, canvas.viewport(), canvas.context());
    return canvas.Read();
  }
  Image Blank(GlContext& gl, int w = 640, int h = 480) {
    testing::GlCanvas canvas(gl, w, h, {kGrey, kGrey, kGrey, 1.0f});
    return canvas.Read();
  }
};

TEST_F(HudTest, FieldsAreTopLeftTheBadgeTopRightAndTheRestUntouched) {
  DDPLAN_REQUIRE_EGL(gl);
  const Image blank = Blank(*gl), hud = Drawn(*gl, Fields());
  // at 640 x 480 the badge is 128 x 34 pixels, 6 from the top and right edges
  const testing::Box fields = testing::ChangedBox(hud, blank);
  EXPECT_LT(fields.x0, 10);
  EXPECT_LT(fields.y0, 10);
  EXPECT_EQ(fields.x1, 634);
  EXPECT_GT(testing::ChangedPixels(hud, blank, 0, 0, 150, 60), 150 * 60 / 2);
  EXPECT_EQ(testing::ChangedPixels(hud, blank, 506, 6, 634, 40), 128 * 34);
  EXPECT_EQ(testing::ChangedPixels(hud, blank, 505, 0, 506, 480), 0);  // left of the badge
  EXPECT_EQ(testing::ChangedPixels(hud, blank, 300, 40, 640, 480), 0);
  EXPECT_EQ(testing::ChangedPixels(hud, blank, 0, 200, 640, 480), 0);
}

TEST_F(HudTest, TheBadgeHasTheColourOfTheStatusLevel) {
  DDPLAN_REQUIRE_EGL(gl);
  // a corner of the badge, clear of its text
  const Image ok = Drawn(*gl, Fields());
  EXPECT_TRUE(
      testing::Near(ok.At(508, 8), Over(0.1f, 0.75f), Over(0.45f, 0.75f), Over(0.15f, 0.75f)));
  const Image fallback = Drawn(*gl, Fields(StatusLevel::kFallback, "fallback"));
  EXPECT_TRUE(
      testing::Near(fallback.At(508, 8), Over(1.0f, 0.95f), Over(0.6f, 0.95f), Over(0.0f, 0.95f)));
  const Image emergency = Drawn(*gl, Fields(StatusLevel::kEmergency, "emergency"));
  EXPECT_TRUE(
      testing::Near(emergency.At(508, 8), Over(0.9f, 0.95f), Over(0.0f, 0.95f), Over(0.0f, 0.95f)));
}

TEST_F(HudTest, OnlyAnEmergencyFramesThePictureInRedThickerInLargerFrames) {
  DDPLAN_REQUIRE_EGL(gl);
  // the frame is max(3, height / 60) pixels wide
  for (const auto& [w, h, thickness] : std::initializer_list<std::tuple<int, int, int>>{
           {640, 480, 8}, {320, 120, 3}, {1280, 720, 12}}) {
    const Image e = Drawn(*gl, Fields(StatusLevel::kEmergency, "emergency"), 2.5, w, h);
    for (const auto& [x, y] : std::initializer_list<std::pair<int, int>>{{w / 2, 0},
                                                                         {w / 2, h - 1},
                                                                         {0, h / 2},
                                                                         {w - 1, h / 2},
                                                                         {w / 2, h - thickness},
                                                                         {thickness - 1, h / 2}}) {
      EXPECT_TRUE(testing::Near(e.At(x, y), 230, 0, 0)) << w << "x" << h << " at " << x << "," << y;
    }
    // just inside the frame, clear of the fields and the badge: the canvas
    EXPECT_TRUE(testing::Near(e.At(w - 1 - thickness, h / 2), 77, 77, 77)) << w << "x" << h;
    EXPECT_TRUE(testing::Near(e.At(w * 3 / 4, h - thickness - 1), 77, 77, 77)) << w << "x" << h;
  }
  for (const StatusLevel level : {StatusLevel::kOk, StatusLevel::kFallback}) {
    const Image image = Drawn(*gl, Fields(level, "x"));
    EXPECT_EQ(testing::ChangedPixels(image, Blank(*gl), 0, 200, 640, 480), 0);
  }
}

TEST_F(HudTest, TheBadgeScalesWithTheFrameButNotBelowItsMinimum) {
  DDPLAN_REQUIRE_EGL(gl);
  // 1280 x 720: 256 x 51, 9 from the edges; 320 x 240: the minimum 90 x 18, 4 from the edges
  for (const auto& [w, h, bw, bh, margin] :
       std::initializer_list<std::tuple<int, int, int, int, int>>{{1280, 720, 256, 51, 9},
                                                                  {320, 240, 90, 18, 4}}) {
    HudFields hud;
    hud.status = "";  // keep the text short: the badge alone is tested
    const Image image = Drawn(*gl, hud, 0.0, w, h), blank = Blank(*gl, w, h);
    const int x0 = w - margin - bw;
    EXPECT_EQ(testing::ChangedPixels(image, blank, x0, margin, w - margin, margin + bh), bw * bh)
        << w;
    EXPECT_EQ(testing::ChangedPixels(image, blank, x0 - 1, 0, x0, h), 0) << w;
    EXPECT_EQ(testing::ChangedPixels(image, blank, w - margin, 0, w, h), 0) << w;
    EXPECT_EQ(testing::ChangedPixels(image, blank, x0, margin + bh, w, h), 0) << w;
  }
}

TEST_F(HudTest, EachFieldIsALineAndEmptyNamesAreLeftOut) {
  DDPLAN_REQUIRE_EGL(gl);
  const Image blank = Blank(*gl);
  const auto text_bottom = [&](const HudFields& hud) {
    const Image image = Drawn(*gl, hud);
    return testing::BoxWhere(
               300, 300,
               [&](int x, int y) { return std::memcmp(image.At(x, y), blank.At(x, y), 3) != 0; })
        .y1;
  };
  HudFields base = Fields();
  const int five = text_bottom(base);  // scenario, planner, time, speed, t_d
  HudFields more = base;
  more.truth = "ped=crosses";
  more.reveal_time_s = 1.2;
  more.notes = {"cells: 4", "no colon here"};
  const int nine = text_bottom(more);
  HudFields fewer = base;
  fewer.scenario.clear();
  fewer.planner.clear();
  const int three = text_bottom(fewer);
  EXPECT_GT(nine, five);
  EXPECT_LT(three, five);
  // lines of one height: four more lines add twice what two fewer take away
  EXPECT_NEAR(nine - five, 2.0 * (five - three), 2.0);
}

TEST_F(HudTest, TheStatusReadsInCapitalsAndAnEmptyOneAsOk) {
  DDPLAN_REQUIRE_EGL(gl);
  const Image lower = Drawn(*gl, Fields(StatusLevel::kFallback, "fallback"));
  EXPECT_EQ(lower.rgb, Drawn(*gl, Fields(StatusLevel::kFallback, "FALLBACK")).rgb);
  EXPECT_EQ(Drawn(*gl, Fields(StatusLevel::kOk, "")).rgb,
            Drawn(*gl, Fields(StatusLevel::kOk, "OK")).rgb);
  // and the word is drawn: another word, other pixels, in the badge alone
  const Image other = Drawn(*gl, Fields(StatusLevel::kFallback, "held"));
  EXPECT_GT(testing::ChangedPixels(lower, other, 506, 6, 634, 40), 0);
  EXPECT_EQ(testing::ChangedPixels(lower, other, 0, 0, 506, 480), 0);
}

TEST_F(HudTest, TheTimeShownIsTheFramesOwn) {
  DDPLAN_REQUIRE_EGL(gl);
  const Image a = Drawn(*gl, Fields(), 2.5), b = Drawn(*gl, Fields(), 7.25);
  EXPECT_GT(testing::ChangedPixels(a, b, 0, 0, 300, 200), 0);
  EXPECT_EQ(testing::ChangedPixels(a, b, 300, 0, 640, 480), 0);
  EXPECT_EQ(a.rgb, Drawn(*gl, Fields(), 2.5).rgb);
}

}  // namespace
}  // namespace ddp::twin::render
