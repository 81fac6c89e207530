#include "twin/render/overlay_frame.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

namespace ddp::twin::render {
namespace {

bool InUnitRange(const Rgba& c) {
  for (const float v : {c.r, c.g, c.b, c.a}) {
    if (!(v >= 0.0f && v <= 1.0f)) return false;
  }
  return true;
}

// how far a colour is from grey (its largest channel minus its smallest)
float Saturation(const Rgba& c) { return std::max({c.r, c.g, c.b}) - std::min({c.r, c.g, c.b}); }

TEST(OverlayFrameTest, ThePaletteHasEightDistinctOpaqueColoursAndCycles) {
  std::set<std::tuple<float, float, float>> seen;
  for (int i = 0; i < 8; ++i) {
    const Rgba c = PaletteColour(i);
    EXPECT_TRUE(InUnitRange(c)) << i;
    EXPECT_EQ(c.a, 1.0f) << i;
    EXPECT_TRUE(seen.insert({c.r, c.g, c.b}).second) << "colour " << i << " repeats";
    for (const int j : {i + 8, i + 16, i - 8}) {
      const Rgba d = PaletteColour(j);
      EXPECT_EQ(std::tie(d.r, d.g, d.b, d.a), std::tie(c.r, c.g, c.b, c.a)) << i << " vs " << j;
    }
  }
}

TEST(OverlayFrameTest, NoPaletteColourPassesForTheEgosBlue) {
  // the ego's chassis is (0.15, 0.35, 0.8): blue well above red and green
  for (int i = 0; i < 8; ++i) {
    const Rgba c = PaletteColour(i);
    EXPECT_FALSE(c.b > c.r + 0.2f && c.b > c.g + 0.1f && c.r < 0.45f) << i;
  }
}

TEST(OverlayFrameTest, ACertainFutureKeepsItsColour) {
  const Rgba base = PaletteColour(1);
  for (const double p : {1.0, 1.5}) {
    const Rgba c = WithProbability(base, p);
    EXPECT_FLOAT_EQ(c.r, base.r) << p;
    EXPECT_FLOAT_EQ(c.g, base.g) << p;
    EXPECT_FLOAT_EQ(c.b, base.b) << p;
    EXPECT_FLOAT_EQ(c.a, base.a) << p;
  }
}

TEST(OverlayFrameTest, UnlikelyFuturesFadeTowardGreyButStayVisible) {
  const Rgba base{1.0f, 0.2f, 0.0f, 1.0f};
  float last_saturation = Saturation(base) + 1.0f, last_alpha = 2.0f;
  for (const double p : {1.0, 0.75, 0.5, 0.25, 0.0}) {
    const Rgba c = WithProbability(base, p);
    EXPECT_TRUE(InUnitRange(c)) << p;
    EXPECT_LT(Saturation(c), last_saturation) << p;
    EXPECT_LT(c.a, last_alpha) << p;
    // the hue stays: red remains the largest channel, blue the smallest
    EXPECT_GT(c.r, c.g) << p;
    EXPECT_GT(c.g, c.b) << p;
    last_saturation = Saturation(c);
    last_alpha = c.a;
  }
  // at p = 0 a quarter of the colour and over half the opacity are left
  const Rgba none = WithProbability(base, 0.0);
  EXPECT_NEAR(Saturation(none), 0.25f * Saturation(base), 1e-6);
  EXPECT_NEAR(none.a, 0.55f, 1e-6);
  const Rgba below = WithProbability(base, -3.0);
  EXPECT_EQ(std::tie(below.r, below.g, below.b, below.a), std::tie(none.r, none.g, none.b, none.a));
}

}  // namespace
}  // namespace ddp::twin::render
