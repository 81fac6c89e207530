#include "twin/sense/localisation_sensor.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ddp::twin {
namespace {

planner::Pose2 At(double t) { return {2.0 * t, -0.3, 0.1 * t}; }

TEST(LocalisationSensor, PerfectIsThePoseNowEveryTick) {
  LocalisationSettings s;
  s.perfect = true;
  LocalisationSensor sensor(s, 1);
  for (int k = 0; k < 10; ++k) {
    const double t = 0.02 * k;
    const auto fix = sensor.Observe(t, At(t));
    ASSERT_TRUE(fix);
    EXPECT_EQ(fix->stamp, t);
    EXPECT_EQ(fix->pose.x, At(t).x);
    EXPECT_EQ(fix->pose.heading, At(t).heading);
  }
  EXPECT_EQ(s.Describe(), "perfect");
}

TEST(LocalisationSensor, FixesAtItsRateTakenOneLatencyAgo) {
  LocalisationSettings s;
  s.rate_hz = 10.0;
  s.latency_s = 0.06;
  s.position_noise = 0.0;
  s.heading_noise = 0.0;
  LocalisationSensor sensor(s, 1);
  int fixes = 0;
  for (int k = 0; k <= 100; ++k) {  // 2 s at 50 Hz
    const double t = 0.02 * k;
    const auto fix = sensor.Observe(t, At(t));
    if (!fix) continue;
    ++fixes;
    EXPECT_LE(fix->stamp, t - 0.06 + 1e-9);  // never newer than the latency allows
    EXPECT_GE(fix->stamp, t - 0.06 - 0.02 - 1e-9);
    EXPECT_EQ(fix->pose.x, At(fix->stamp).x);  // the recorded true pose of then
  }
  EXPECT_NEAR(fixes, 20, 1);
}

TEST(LocalisationSensor, NoiseIsSeeded) {
  LocalisationSettings s;
  s.latency_s = 0.0;
  s.position_noise = 0.05;
  s.heading_noise = 0.02;
  LocalisationSensor a(s, 3), b(s, 3), c(s, 4);
  double sq = 0.0;
  int n = 0;
  bool differs = false;
  for (int k = 0; k < 5000; ++k) {
    const double t = 0.02 * k;
    const auto fa = a.Observe(t, At(t)), fb = b.Observe(t, At(t)), fc = c.Observe(t, At(t));
    ASSERT_EQ(fa.has_value(), fb.has_value());
    if (!fa) continue;
    EXPECT_EQ(fa->pose.x, fb->pose.x);
    differs = differs || fa->pose.x != fc->pose.x;
    sq += std::pow(fa->pose.y - At(fa->stamp).y, 2);
    ++n;
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(std::sqrt(sq / n), 0.05, 0.006);
}

}  // namespace
}  // namespace ddp::twin
