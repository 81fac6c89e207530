#include "twin/render/st_inset.h"

#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "gl_canvas.h"
#include "gl_test_support.h"
#include "image_probe.h"

namespace ddp::twin::render {
namespace {

// the colours the tests give: a green future, a red trunk, a blue branch; magenta and white
// are the inset's own reveal and decision lines
constexpr Rgba kGreen{0.0f, 1.0f, 0.0f, 1.0f}, kRed{1.0f, 0.0f, 0.0f, 1.0f},
    kBlue{0.0f, 0.0f, 1.0f, 1.0f};
bool IsBand(const std::uint8_t* p) { return p[1] > 90 && p[0] < 60 && p[2] < 60; }
bool IsRed(const std::uint8_t* p) { return p[0] > 180 && p[1] < 60 && p[2] < 60; }
bool IsBlue(const std::uint8_t* p) { return p[2] > 180 && p[0] < 60 && p[1] < 60; }
bool IsMagenta(const std::uint8_t* p) { return p[0] > 200 && p[1] < 100 && p[2] > 180; }
bool IsWhite(const std::uint8_t* p) { return p[0] > 230 && p[1] > 230 && p[2] > 230; }

// the inset's viewport in a 320 x 240 canvas: MuJoCo's pixels (from the bottom left), and
// the same rectangle top-down
constexpr mjrRect kViewport = {20, 30, 200, 150};
constexpr int kTop = 240 - 30 - 150, kBottom = 240 - 30;

StBand Band(std::vector<double> t, std::vector<double> lo, std::vector<double> hi) {
  return {std::move(t), std::move(lo), std::move(hi)};
}

// s over [0, 10] and t over [0, 5], a vertical reveal line at t_reveal marking where t lies and
// how far the pane reaches (the line runs over the whole s range)
StInset Fixed(double t_reveal) {
  StInset st;
  st.s_range = std::array<double, 2>{0.0, 10.0};
  st.reveal_time_s = t_reveal;
  return st;
}

class StInsetTest : public ::testing::Test {
 protected:
  Image Drawn(GlContext& gl, const StInset& st) {
    testing::GlCanvas canvas(gl, 320, 240);
    labels_.clear();
    painter_.Draw(st, kViewport, 240, &fonts_, canvas.context(), &labels_);
    return canvas.Read();
  }
  Image Blank(GlContext& gl) { return testing::GlCanvas(gl, 320, 240).Read(); }
  StInsetPainter painter_;
  Fonts fonts_;
  std::vector<TextLabel> labels_;
};

// the pixel column of time t and the pane's rows, from where a reveal line at t is drawn
struct Pane {
  double x;         // the reveal line's column
  int top, bottom;  // its rows [top, bottom): s_range[1] to s_range[0]
  double Row(double s, double s0, double s1) const {
    return bottom - (s - s0) / (s1 - s0) * (bottom - top);
  }
};
Pane PaneOf(const Image& image) {
  const testing::Box m = testing::BoxOf(image, IsMagenta);
  return {0.5 * (m.x0 + m.x1), m.y0, m.y1};
}

TEST_F(StInsetTest, AnEmptyInsetDrawsNothing) {
  DDPLAN_REQUIRE_EGL(gl);
  const Image blank = Blank(*gl);
  StInset st;
  st.decision_time_s = 1.0;
  st.trunk = {{0.0}, {0.0}, kRed};  // one point is no curve
  EXPECT_EQ(Drawn(*gl, st).rgb, blank.rgb);
  st.futures.push_back({"walks_on", 1.0, kGreen, {}});  // a future, even without obstacles
  EXPECT_NE(Drawn(*gl, st).rgb, blank.rgb);
}

TEST_F(StInsetTest, EverythingIsDrawnInsideTheViewport) {
  DDPLAN_REQUIRE_EGL(gl);
  StInset st = Fixed(3.0);
  st.decision_time_s = 2.0;
  st.futures.push_back({"crosses", 0.5, kGreen, {Band({-1.0, 9.0}, {-5.0, -5.0}, {20, 20})}});
  st.trunk = {{-1.0, 2.0}, {-3.0, 4.0}, kRed};
  st.branches.push_back({{2.0, 9.0}, {4.0, 30.0}, kBlue});
  const Image image = Drawn(*gl, st);
  const testing::Box changed = testing::ChangedBox(image, Blank(*gl));
  EXPECT_GE(changed.x0, kViewport.left);
  EXPECT_LE(changed.x1, kViewport.left + kViewport.width);
  EXPECT_GE(changed.y0, kTop);
  EXPECT_LE(changed.y1, kBottom);
  // the band, clipped to the pane: inside the s and t range, so inside the reveal line's rows
  const Pane pane = PaneOf(image);
  const testing::Box band = testing::BoxOf(image, IsBand);
  ASSERT_GT(band.count, 0);
  EXPECT_GE(band.y0, pane.top - 1);
  EXPECT_LE(band.y1, pane.bottom + 1);
}

TEST_F(StInsetTest, ABandCoversItsArcLengthsEachSampleHeldUntilTheNext) {
  DDPLAN_REQUIRE_EGL(gl);
  // s in [1, 2] from t = 1 until t = 3, then s in [6, 7]
  StInset st = Fixed(3.0);
  st.decision_time_s = 1.0;
  st.futures.push_back({"crosses", 0.5, kGreen, {Band({1.0, 3.0, 4.0}, {1, 6, 6}, {2, 7, 7})}});
  const Image image = Drawn(*gl, st);
  const Pane pane = PaneOf(image);
  const auto band_in = [&](double s_lo, double s_hi) {
    const int y0 = static_cast<int>(pane.Row(s_hi, 0, 10)) + 1;
    const int y1 = static_cast<int>(pane.Row(s_lo, 0, 10)) - 1;
    return testing::BoxWhere(image.width, image.height, [&](int x, int y) {
      return y >= y0 && y < y1 && IsBand(image.At(x, y));
    });
  };
  const testing::Box early = band_in(1, 2), late = band_in(6, 7);
  ASSERT_GT(early.count, 0);
  ASSERT_GT(late.count, 0);
  // the early part ends, and the late one starts, at t = 3 (the reveal line)
  EXPECT_NEAR(early.x1, pane.x, 2.0);
  EXPECT_NEAR(late.x0, pane.x, 2.0);
  // and the early part starts at t = 1, where the decision line is drawn: white, the pixels
  // of the pane that a draw without it does not have
  StInset undecided = st;
  undecided.decision_time_s.reset();
  const Image without = Drawn(*gl, undecided);
  const testing::Box decision = testing::BoxWhere(image.width, image.height, [&](int x, int y) {
    return y > pane.top && y < pane.bottom - 1 &&
           std::memcmp(image.At(x, y), without.At(x, y), 3) != 0;
  });
  ASSERT_GT(decision.count, 0);
  EXPECT_LE(decision.x1 - decision.x0, 3);
  // at least one column of it white from top to bottom (its edges are blended)
  const int white = testing::BoxWhere(image.width, image.height, [&](int x, int y) {
                      return x >= decision.x0 && x < decision.x1 && y >= decision.y0 &&
                             y < decision.y1 && IsWhite(image.At(x, y));
                    }).count;
  EXPECT_GE(white, decision.y1 - decision.y0 - 2);
  EXPECT_NEAR(early.x0, 0.5 * (decision.x0 + decision.x1), 2.0);
  // nothing of the band between s = 2 and s = 6
  EXPECT_EQ(band_in(2.3, 5.7).count, 0);
  // the band's colour is its future's: no band pixels when the future is red
  st.futures[0].colour = kRed;
  EXPECT_EQ(testing::BoxOf(Drawn(*gl, st), IsBand).count, 0);
}

TEST_F(StInsetTest, TheTrunkAndEachBranchAreLinesInTheirColours) {
  DDPLAN_REQUIRE_EGL(gl);
  StInset st = Fixed(2.0);  // the trunk ends and the branch starts at t = 2
  st.trunk = {{0.0, 2.0}, {0.0, 4.0}, kRed};
  st.branches.push_back({{2.0, 5.0}, {4.0, 10.0}, kBlue});
  const Image image = Drawn(*gl, st);
  const Pane pane = PaneOf(image);
  const testing::Box trunk = testing::BoxOf(image, IsRed), branch = testing::BoxOf(image, IsBlue);
  ASSERT_GT(trunk.count, 20);
  ASSERT_GT(branch.count, 20);
  EXPECT_NEAR(trunk.x1, pane.x, 3.0);
  EXPECT_NEAR(branch.x0, pane.x, 3.0);
  // the trunk rises from s = 0 to s = 4, the branch on to the top of the pane
  EXPECT_NEAR(trunk.y1, pane.bottom, 3.0);
  EXPECT_NEAR(trunk.y0, pane.Row(4.0, 0, 10), 3.0);
  EXPECT_NEAR(branch.y0, pane.top, 3.0);
}

TEST_F(StInsetTest, WithoutARangeTheSAxisFitsTheDataPaddedButNotBelowZero) {
  DDPLAN_REQUIRE_EGL(gl);
  StInset st;
  st.reveal_time_s = 2.5;
  st.trunk = {{0.0, 5.0}, {100.0, 200.0}, kRed};
  Image image = Drawn(*gl, st);
  Pane pane = PaneOf(image);
  testing::Box trunk = testing::BoxOf(image, IsRed);
  // 5 % of the span on either side: the curve takes 100 / 110 of the pane's height
  EXPECT_NEAR(static_cast<double>(trunk.y1 - trunk.y0) / (pane.bottom - pane.top), 1.0 / 1.1, 0.04);
  // data from s = 0: no padding below it
  st.trunk = {{0.0, 5.0}, {0.0, 10.0}, kRed};
  image = Drawn(*gl, st);
  pane = PaneOf(image);
  trunk = testing::BoxOf(image, IsRed);
  EXPECT_NEAR(trunk.y1, pane.bottom, 2.0);
  EXPECT_NEAR(trunk.y0, pane.Row(10.0, 0.0, 10.5), 2.0);
}

TEST_F(StInsetTest, DrawingAgainGivesTheSamePixels) {
  DDPLAN_REQUIRE_EGL(gl);
  StInset st = Fixed(3.0);
  st.decision_time_s = 1.0;
  st.futures.push_back({"crosses", 0.5, kGreen, {Band({1.0, 3.0}, {1, 1}, {2, 2})}});
  st.trunk = {{0.0, 1.0}, {0.0, 2.0}, kRed};
  // the painter hides its background for the second pass; it must show it again next time
  const Image first = Drawn(*gl, st);
  EXPECT_EQ(Drawn(*gl, st).rgb, first.rgb);
}

}  // namespace
}  // namespace ddp::twin::render
