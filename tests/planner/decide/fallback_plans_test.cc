#include "planner/decide/fallback_plans.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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

// The appended step drives the acceleration toward zero: from a = 0.5 at the end, jerk
// −a/dt = −5 (within the limits) brings it to 0 in that step.
TEST(FallbackPlansTest, TheAppendedStepEasesTheAccelerationOff) {
  BranchTrajectory b = BranchTrajectory::Starting({0.0, 0.5, 0.0}, kH.steps);
  for (int k = 0; k < kH.steps; ++k) b.StepFrom(k, k < 5 ? 1.0 : 0.0, kH.dt);
  ASSERT_NEAR(b.a[kH.steps], 0.5, 1e-12);
  ASSERT_LT(b.v[kH.steps], kLim.v_max - 0.1);  // far from the speed cap
  const BranchTrajectory s = ShiftOneStep(b, kH, kLim);
  EXPECT_NEAR(s.j[kH.steps - 1], -5.0, 1e-9);
  EXPECT_NEAR(s.a[kH.steps], 0.0, 1e-9);
  EXPECT_NEAR(JerkStep(s.At(kH.steps - 1), s.j[kH.steps - 1], kH.dt).v, s.v[kH.steps], 1e-12);
}

// A previous plan of two branches on the path, made with the ego at s = 10: "slow" stops,
// "fast" cruises at 2 m/s.
Plan Previous() {
  Plan plan;
  plan.status = PlanStatus::kOk;
  plan.horizon = kH;
  PlanBranch slow, fast;
  slow.future = "slow";
  slow.probability = 0.3;
  slow.trajectory = EmergencyStop({10.0, 2.0, 0.0}, kH, kLim);
  fast.future = "fast";
  fast.probability = 0.7;
  fast.trajectory = BranchTrajectory::Starting({10.0, 2.0, 0.0}, kH.steps);
  for (int k = 0; k < kH.steps; ++k) fast.trajectory.StepFrom(k, 0.0, kH.dt);
  plan.branches = {slow, fast};
  return plan;
}

// Now: one step later, the ego where the plans put it (s = 10.2, moving at 2 m/s).
PlanningProblem Now() {
  PlanningProblem p;
  p.horizon = kH;
  p.limits = kLim;
  p.ego = {10.2, 2.0, 0.0};
  return p;
}

Future Revealed(const std::string& name, std::vector<StObstacle> obstacles) {
  Future f;
  f.name = name;
  f.obstacles = std::move(obstacles);
  return f;
}

TEST(FallbackPlansTest, ShiftedBackupTakesTheRevealedFuturesBranchFirst) {
  const PlanningProblem now = Now();
  const EgoFrame frame(now);
  const Plan previous = Previous();
  // nothing in the way: the revealed future's own branch, though less probable
  const std::optional<BranchTrajectory> own =
      ShiftedBackup(previous, now, Revealed("slow", {}), frame);
  ASSERT_TRUE(own.has_value());
  EXPECT_EQ(own->s[0], previous.branches[0].trajectory.s[1]);
  EXPECT_EQ(own->v[3], previous.branches[0].trajectory.v[4]);
  // another future revealed: the most probable branch first
  const std::optional<BranchTrajectory> likely =
      ShiftedBackup(previous, now, Revealed("other", {}), frame);
  ASSERT_TRUE(likely.has_value());
  EXPECT_EQ(likely->v[3], 2.0);
}

TEST(FallbackPlansTest, ShiftedBackupSkipsBranchesThatMeetAnObstacle) {
  const PlanningProblem now = Now();
  const EgoFrame frame(now);
  Plan previous = Previous();
  // in the ego frame (s = 0 now) an obstacle 2–3 m ahead from 0.5 s on: the cruise at 2 m/s
  // reaches it, the stop does not
  const Future ahead = Revealed("fast", {StObstacle::Rectangle("x", 0.5, 5.0, 2.0, 3.0)});
  const std::optional<BranchTrajectory> stop = ShiftedBackup(previous, now, ahead, frame);
  ASSERT_TRUE(stop.has_value());
  EXPECT_EQ(stop->s[0], previous.branches[0].trajectory.s[1]);  // "slow", on the path
  // without the stop (dropped futures are never used) nothing is left
  previous.branches[0].dropped = true;
  EXPECT_FALSE(ShiftedBackup(previous, now, ahead, frame).has_value());
}

TEST(FallbackPlansTest, NoShiftedBackupOfAnEmergencyOrAnotherHorizon) {
  const PlanningProblem now = Now();
  const EgoFrame frame(now);
  Plan previous = Previous();
  previous.status = PlanStatus::kEmergency;
  EXPECT_FALSE(ShiftedBackup(previous, now, Revealed("slow", {}), frame).has_value());
  previous = Previous();
  previous.status = PlanStatus::kFallback;  // a fallback may be shifted again
  EXPECT_TRUE(ShiftedBackup(previous, now, Revealed("slow", {}), frame).has_value());
  PlanningProblem other = now;
  other.horizon.dt = 0.05;
  EXPECT_FALSE(ShiftedBackup(previous, other, Revealed("slow", {}), frame).has_value());
  other = now;
  other.horizon.steps = kH.steps + 1;
  EXPECT_FALSE(ShiftedBackup(previous, other, Revealed("slow", {}), frame).has_value());
}

}  // namespace
}  // namespace ddp::planner
