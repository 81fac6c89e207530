#include "twin/render/speed_trace.h"

#include <gtest/gtest.h>

#include "gl_canvas.h"
#include "gl_test_support.h"
#include "image_probe.h"

namespace ddp::twin::render {
namespace {

// the trace's line colour (0.35, 0.75, 1.0) on a dark plot
bool IsTrace(const std::uint8_t* p) { return p[2] > 200 && p[1] > 150 && p[1] < 230 && p[0] < 140; }

// samples every 0.1 s over [t0, t1] at speed v
SpeedTrace Constant(double t0, double t1, double v) {
  SpeedTrace trace;
  for (int k = 0; t0 + 0.1 * k <= t1 + 1e-9; ++k) {
    trace.t.push_back(t0 + 0.1 * k);
    trace.v.push_back(v);
  }
  return trace;
}

// the inset's viewport in a 320 x 240 canvas: MuJoCo's pixels (from the bottom left), and
// the same rectangle top-down
constexpr mjrRect kViewport = {20, 30, 200, 150};
constexpr int kTop = 240 - 30 - 150, kBottom = 240 - 30;

class SpeedTraceTest : public ::testing::Test {
 protected:
  Image Drawn(GlContext& gl, const SpeedTrace& trace, double now) {
    testing::GlCanvas canvas(gl, 320, 240);
    labels_.clear();
    painter_.Draw(trace, now, kViewport, 240, canvas.context(), &labels_);
    return canvas.Read();
  }
  Image Blank(GlContext& gl) { return testing::GlCanvas(gl, 320, 240).Read(); }
  SpeedTracePainter painter_;
  std::vector<TextLabel> labels_;
};

TEST_F(SpeedTraceTest, NothingIsDrawnWithFewerThanTwoSamplesInTheWindow) {
  DDPLAN_REQUIRE_EGL(gl);
  const Image blank = Blank(*gl);
  EXPECT_EQ(Drawn(*gl, SpeedTrace{}, 5.0).rgb, blank.rgb);
  EXPECT_EQ(Drawn(*gl, Constant(5.0, 5.0, 1.0), 5.0).rgb, blank.rgb);   // one sample
  EXPECT_EQ(Drawn(*gl, Constant(6.0, 9.0, 1.0), 5.0).rgb, blank.rgb);   // all after now
  EXPECT_EQ(Drawn(*gl, Constant(0.0, 4.0, 1.0), 20.0).rgb, blank.rgb);  // all before the window
}

TEST_F(SpeedTraceTest, TheLineIsInItsColourInsideTheViewport) {
  DDPLAN_REQUIRE_EGL(gl);
  const Image image = Drawn(*gl, Constant(0.0, 10.0, 1.5), 10.0), blank = Blank(*gl);
  const testing::Box line = testing::BoxOf(image, IsTrace);
  ASSERT_GT(line.count, 100);
  const testing::Box changed = testing::ChangedBox(image, blank);
  EXPECT_GE(changed.x0, kViewport.left);
  EXPECT_LE(changed.x1, kViewport.left + kViewport.width);
  EXPECT_GE(changed.y0, kTop);
  EXPECT_LE(changed.y1, kBottom);
  // a constant speed is a horizontal line across most of the plot
  EXPECT_LE(line.y1 - line.y0, 4);
  EXPECT_GT(line.x1 - line.x0, kViewport.width / 2);
}

TEST_F(SpeedTraceTest, SpeedRisesUpThePlotToVMaxAtItsTop) {
  DDPLAN_REQUIRE_EGL(gl);
  const auto row = [&](double v, double v_max) {
    SpeedTrace trace = Constant(0.0, 10.0, v);
    trace.v_max = v_max;
    const testing::Box line = testing::BoxOf(Drawn(*gl, trace, 10.0), IsTrace);
    return 0.5 * (line.y0 + line.y1);
  };
  const double low = row(0.75, 3.0), mid = row(1.5, 3.0), high = row(2.25, 3.0);
  EXPECT_GT(low, mid + 10);  // rows count down from the top
  EXPECT_GT(mid, high + 10);
  EXPECT_NEAR(low - mid, mid - high, 2.0);  // linear
  EXPECT_NEAR(row(3.0, 6.0), mid, 1.0);     // halfway up whatever the axis' top
}

TEST_F(SpeedTraceTest, SamplesOutsideTheLastWindowUpToNowAreNotDrawn) {
  DDPLAN_REQUIRE_EGL(gl);
  const SpeedTrace inside = Constant(10.0, 20.0, 1.5);  // window 10 s, now 20 s
  SpeedTrace around = Constant(0.0, 9.9, 0.2);
  for (size_t i = 0; i < inside.t.size(); ++i) {
    around.t.push_back(inside.t[i]);
    around.v.push_back(inside.v[i]);
  }
  for (const double t : {20.1, 21.0, 25.0}) {
    around.t.push_back(t);
    around.v.push_back(2.9);
  }
  EXPECT_EQ(Drawn(*gl, around, 20.0).rgb, Drawn(*gl, inside, 20.0).rgb);
}

TEST_F(SpeedTraceTest, TheTimeAxisSpansTheWindowEndingNowOrStartingAtZero) {
  DDPLAN_REQUIRE_EGL(gl);
  const double full = [&] {
    const testing::Box b = testing::BoxOf(Drawn(*gl, Constant(10.0, 20.0, 1.5), 20.0), IsTrace);
    return static_cast<double>(b.x1 - b.x0);
  }();
  // the last half of the window: the right half of the axis
  const testing::Box late = testing::BoxOf(Drawn(*gl, Constant(15.0, 20.0, 1.5), 20.0), IsTrace);
  EXPECT_NEAR(late.x1 - late.x0, 0.5 * full, 3.0);
  // 4 s into a run the axis is [0, 10]: the line takes its first 40 %, from the same left end
  const testing::Box early = testing::BoxOf(Drawn(*gl, Constant(0.0, 4.0, 1.5), 4.0), IsTrace);
  const testing::Box whole = testing::BoxOf(Drawn(*gl, Constant(0.0, 10.0, 1.5), 10.0), IsTrace);
  EXPECT_NEAR(early.x0, whole.x0, 1.0);
  EXPECT_NEAR(early.x1 - early.x0, 0.4 * (whole.x1 - whole.x0), 3.0);
  EXPECT_NEAR(late.x1, whole.x1, 1.0);
}

}  // namespace
}  // namespace ddp::twin::render
