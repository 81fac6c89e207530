#include "planner/predict/route_anchor.h"

#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>

namespace ddp::planner {
namespace {

// 1 m/s for 2 s, a 3 s pause at arc 2, then 1 m/s on
AgentMotion Pausing() {
  return AgentMotion(Path({{0, 0}, {20, 0}}),
                     SpeedProfile::Piecewise({{0, 1}, {2, 1}, {2.001, 0}, {5, 0}, {5.001, 1}}));
}

TrackState At(double t, double x, double vx) {
  TrackState s;
  s.t = t;
  s.x << x, 0.0, vx, 0.0;
  s.P = Eigen::Vector4d(1e-4, 1e-4, 1e-3, 1e-3).asDiagonal();
  return s;
}

TEST(RouteAnchorTest, TheRateIsLearnedWhileBothMove) {
  const PhaseProfile profile(Pausing());
  std::optional<RouteAnchor> a;
  for (int k = 0; k <= 15; ++k) a = Reanchor(profile, a, At(0.1 * k, 0.7 * 0.1 * k, 0.7), {});
  EXPECT_NEAR(a->rate, 0.7, 0.05);  // 30 % slower than scripted
  EXPECT_LT(a->rate_var, 0.3 * 0.3);
  EXPECT_NEAR(a->phase, 1.05, 0.01);  // where the script is at 1.05 m
}

TEST(RouteAnchorTest, AWaitIsNoEvidenceOfASlowerAgentAndAPauseLastsFromArrival) {
  const PhaseProfile profile(Pausing());
  std::optional<RouteAnchor> a;
  // stands at its start for 1 s although the script walks: the phase stays 0, r is not learned
  for (int k = 0; k <= 10; ++k) a = Reanchor(profile, a, At(0.1 * k, 0.0, 0.0), {});
  EXPECT_LE(a->phase, 0.031);  // within PhaseWindow (3 σ = 3 cm) of its start
  EXPECT_EQ(a->rate, 1.0);
  EXPECT_GT(a->rate_var, 0.3 * 0.3);  // only its uncertainty grew
  // arrives at the pause 1 s late (t = 3): the phase is the pause's start, and 2 s later
  // (t = 5, when the script has already walked on) it is still inside the pause
  for (int k = 11; k <= 30; ++k) {
    const double t = 0.1 * k;
    a = Reanchor(profile, a, At(t, t - 1.0, 1.0), {});
  }
  EXPECT_NEAR(a->phase, 2.0, 0.05);
  for (int k = 31; k <= 50; ++k) a = Reanchor(profile, a, At(0.1 * k, 2.0005, 0.0), {});
  EXPECT_GT(a->phase, 3.5);
  EXPECT_LT(a->phase, 5.0);
  // the prediction stands until the pause's scripted end, then walks
  EXPECT_NEAR(ArcAfter(profile, *a, 0.5, a->rate), a->s, 1e-6);
  EXPECT_GT(ArcAfter(profile, *a, 2.0, a->rate), a->s + 0.5);
}

TEST(RouteAnchorTest, RejectsBadValues) {
  RateParams bad;
  bad.min_speed = 0.0;
  EXPECT_THROW(Validate(bad), std::invalid_argument);
  RateParams nan;
  nan.max = NAN;
  EXPECT_THROW(Validate(nan), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::planner
