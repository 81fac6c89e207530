// The deviated truth (twin/scenario/truth_deviation.h): s'(t) = s(k·(t − τ)) along the same route,
// checked against the scripted motion itself at many times.

#include "twin/scenario/truth_deviation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ddp::twin {
namespace {

using planner::AgentMotion;
using planner::Path;
using planner::Point2;
using planner::SpeedProfile;

// a route with a turn, and a speed script that walks, stops and walks on
AgentMotion Script() {
  return AgentMotion(Path({Point2(0, 0), Point2(3, 0), Point2(3, -4)}),
                     SpeedProfile::Piecewise({{0.0, 1.0}, {1.0, 1.0}, {1.5, 0.0},
                                              {2.5, 0.0}, {3.0, 0.8}}));
}

// the scripted pose at script time u (at the start before the script begins)
planner::Pose2 ScriptedAt(const AgentMotion& m, double u) { return m.PoseAt(std::max(u, 0.0)); }

void ExpectFollows(const AgentMotion& original, const TruthDeviation& d, double tol) {
  const AgentMotion deviated = DeviateMotion(original, d);
  for (double t = 0.0; t <= 12.0; t += 0.01) {
    const planner::Pose2 want = ScriptedAt(original, d.speed_scale * (t - d.time_shift_s));
    const planner::Pose2 got = deviated.PoseAt(t);
    ASSERT_NEAR(got.x, want.x, tol) << "t " << t;
    ASSERT_NEAR(got.y, want.y, tol) << "t " << t;
  }
}

TEST(TruthDeviation, TheIdentityIsTheScript) {
  ExpectFollows(Script(), {}, 1e-12);
  EXPECT_TRUE(TruthDeviation{}.IsIdentity());
}

TEST(TruthDeviation, ALaterStartWaitsAtTheStartThenPlaysTheScript) {
  // the 1 ms ramp differs from the ideal step by at most v·0.5 ms inside the ramp
  ExpectFollows(Script(), {0.7, 1.0}, 1e-3);
  const AgentMotion late = DeviateMotion(Script(), {0.7, 1.0});
  EXPECT_EQ(late.PoseAt(0.6).x, 0.0);
  EXPECT_NEAR(late.ArcAt(0.7 + 1.0), Script().ArcAt(1.0), 1e-9);
}

TEST(TruthDeviation, ASoonerStartIsAheadOnItsRouteAtTimeZero) {
  ExpectFollows(Script(), {-0.4, 1.0}, 1e-9);
  const AgentMotion soon = DeviateMotion(Script(), {-0.4, 1.0});
  EXPECT_NEAR(soon.PoseAt(0.0).x, 0.4, 1e-12);
  // past the turn: the cut route still turns where the script does
  ExpectFollows(Script(), {-3.6, 1.0}, 1e-9);
}

TEST(TruthDeviation, ScalingPlaysTheScriptFasterOrSlowerOnTheSameRoute) {
  ExpectFollows(Script(), {0.0, 1.25}, 1e-9);
  ExpectFollows(Script(), {0.0, 0.75}, 1e-9);
  ExpectFollows(Script(), {0.5, 0.8}, 1e-3);
  ExpectFollows(Script(), {-0.5, 1.3}, 1e-9);
  // a constant speed scales to k times that speed
  const AgentMotion walk(Path({Point2(0, 0), Point2(10, 0)}), SpeedProfile::Constant(1.2));
  EXPECT_NEAR(DeviateMotion(walk, {0.0, 1.25}).SpeedAt(2.0), 1.5, 1e-12);
  ExpectFollows(walk, {1.0, 0.5}, 1e-3);
}

TEST(TruthDeviation, AStartPastTheRouteEndStandsAtTheEnd) {
  const AgentMotion walk(Path({Point2(0, 0), Point2(2, 0)}), SpeedProfile::Constant(1.0));
  const AgentMotion soon = DeviateMotion(walk, {-5.0, 1.0});
  EXPECT_NEAR(soon.PoseAt(0.0).x, 2.0, 1e-5);
  EXPECT_NEAR(soon.PoseAt(3.0).x, 2.0, 1e-5);
}

TEST(TruthDeviation, BadParametersThrow) {
  EXPECT_THROW(DeviateMotion(Script(), {0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(DeviateMotion(Script(), {0.0, -1.0}), std::invalid_argument);
  EXPECT_THROW(DeviateMotion(Script(), {std::nan(""), 1.0}), std::invalid_argument);
  EXPECT_THROW(DeviateMotion(Script(), {0.0, INFINITY}), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::twin
