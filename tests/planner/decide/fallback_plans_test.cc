#include "planner/decide/fallback_plans.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ddp::planner {
namespace {

const Horizon kH{0.1, 50};
const Limits kLim{3.0, -3.0, 2.0, -10.0, 10.0};

TEST(FallbackPlansTest, EmergencyStopBrakesAtAMinAndComesToRest) {
  const BranchTrajectory b = EmergencyStop({0.0, 2.0, 0.5}, kH, kLim);
  double min_a = 0.0;
  int rest = -1;
  for (int k = 0; k < kH.steps; ++k) {
    EXPECT_GE(b.j[k], kLim.j_min - 1e-9);
    EXPECT_LE(b.j[k], kLim.j_max + 1e-9);
    EXPECT_GE(b.v[k + 1], 0.0);
    EXPECT_GE(b.s[k + 1], b.s[k] - 1e-12);
    min_a = std::min(min_a, b.a[k + 1]);
    if (rest < 0 && b.v[k + 1] == 0.0) rest = k + 1;
  }
  EXPECT_NEAR(min_a, kLim.a_min, 1e-9);
  ASSERT_GT(rest, 0);
  for (int k = rest; k <= kH.steps; ++k) EXPECT_EQ(b.v[k], 0.0);
  // jerk-limited braking from 2 m/s: a little more than v²/(2|a_min|) = 0.67 m
  EXPECT_GT(b.s[kH.steps], 0.67);
  EXPECT_LT(b.s[kH.steps], 1.2);
}

// Issue #12: a start at rest with a < 0 held v = 0 with a < 0 at steps 0 and 1 (the stop
// ramped a up at j_max), two steps that break the dynamics where the README allows one.
TEST(FallbackPlansTest, AStartAtRestWithNegativeAccelerationHasOneRestStep) {
  for (double a0 : {-2.0, -0.1, -3.0}) {
    const BranchTrajectory b = EmergencyStop({0.0, 0.0, a0}, kH, kLim);
    int broken = 0;
    for (int k = 0; k < kH.steps; ++k) {
      const EgoState next = JerkStep(b.At(k), b.j[k], kH.dt);
      const bool holds = std::abs(next.s - b.s[k + 1]) < 1e-9 &&
                         std::abs(next.v - b.v[k + 1]) < 1e-9 &&
                         std::abs(next.a - b.a[k + 1]) < 1e-9;
      broken += holds ? 0 : 1;
      EXPECT_EQ(b.v[k + 1], 0.0) << k;
      EXPECT_EQ(b.a[k + 1], 0.0) << "a < 0 held at rest at step " << k + 1;
      EXPECT_EQ(b.s[k + 1], 0.0);
    }
    EXPECT_EQ(broken, 1) << "a0 = " << a0;
  }
  // at rest with a = 0 nothing breaks
  const BranchTrajectory still = EmergencyStop({1.0, 0.0, 0.0}, kH, kLim);
  for (int k = 0; k < kH.steps; ++k) EXPECT_EQ(JerkStep(still.At(k), still.j[k], kH.dt).v, 0.0);
}

TEST(FallbackPlansTest, ShiftDropsTheFirstStepAndKeepsDynamics) {
  const BranchTrajectory b = EmergencyStop({0.0, 2.0, 0.0}, kH, kLim);
  const BranchTrajectory s = ShiftOneStep(b, kH, kLim);
  for (int k = 0; k < kH.steps; ++k) EXPECT_DOUBLE_EQ(s.s[k], b.s[k + 1]);
  EXPECT_GE(s.v[kH.steps], 0.0);
  EXPECT_EQ(s.j.size(), kH.steps);
}

}  // namespace
}  // namespace ddp::planner
