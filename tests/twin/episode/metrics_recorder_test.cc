#include "twin/episode/metrics_recorder.h"

#include <gtest/gtest.h>

namespace ddp::twin {
namespace {

// a plan with `planned` futures planned (and one more dropped), the reveal at reveal_step
planner::Plan PlanWith(planner::PlanStatus status, int decision_step, int planned = 2,
                       int reveal_step = 30) {
  planner::Plan p;
  p.status = status;
  p.planner = planner::PlannerKind::kMulti;
  p.horizon = {0.1, 50};
  p.decision_step = decision_step;
  p.stats.solve_ms = 1.0 + decision_step;
  p.stats.reveal_step = reveal_step;
  p.branches.resize(planned + 1);
  p.branches.back().dropped = true;
  return p;
}

TEST(MetricsRecorder, CountsPlansAndTheShortestLockedTrunk) {
  RunMetrics id;
  id.scenario = "s";
  MetricsRecorder rec(id, 10.0);
  rec.OnPlan(PlanWith(planner::PlanStatus::kOk, 12), 0.0, 2.0);
  rec.OnPlan(PlanWith(planner::PlanStatus::kOk, 7), 0.1, 2.0);
  // one future planned (the other dropped: decided already): nothing to lock
  rec.OnPlan(PlanWith(planner::PlanStatus::kOk, 3, 1), 0.2, 2.0);
  // the futures are told apart now (reveal step 0): t_d = 0 is no choice
  rec.OnPlan(PlanWith(planner::PlanStatus::kOk, 0, 2, 0), 0.3, 2.0);
  rec.OnPlan(PlanWith(planner::PlanStatus::kFallback, 50), 0.4, 2.0);
  rec.OnPlan(PlanWith(planner::PlanStatus::kEmergency, 50), 0.5, 2.0);
  const RunMetrics m = rec.Finish(3.0, 0.5, 5.0, "tree_ipm", 0.1);
  EXPECT_EQ(m.scenario, "s");
  EXPECT_EQ(m.cycles, 6);
  EXPECT_EQ(m.fallbacks, 1);
  EXPECT_EQ(m.emergencies, 1);
  EXPECT_NEAR(m.min_decision_time_s, 0.7, 1e-12);
  EXPECT_EQ(m.solver, "tree_ipm");
  EXPECT_DOUBLE_EQ(m.plan_ms.max, 51.0);
  EXPECT_DOUBLE_EQ(m.progress_m, 3.0);
}

TEST(MetricsRecorder, NoUncertainCycleReadsTheHorizon) {
  MetricsRecorder rec({}, 10.0);
  rec.OnPlan(PlanWith(planner::PlanStatus::kOk, 50, 1), 0.0, 1.0);
  EXPECT_DOUBLE_EQ(rec.Finish(0, 0, 5.0, "x", 0).min_decision_time_s, 5.0);
}

TEST(MetricsRecorder, SafetyFromContactsAndClearance) {
  MetricsRecorder rec({}, 10.0);
  StepReport a;
  a.first_contact = {std::nullopt, std::nullopt};
  a.min_clearance = {0.4, 0.9};
  StepReport b;
  b.first_contact = {std::nullopt, 2.5};
  b.min_clearance = {0.3, 0.0};
  StepReport c;
  c.first_contact = {2.4, std::nullopt};  // an earlier contact reported later still counts
  c.min_clearance = {0.0, 0.2};
  rec.OnStep(a);
  RunMetrics m = rec.Finish(0, 0, 5, "x", 0);
  EXPECT_FALSE(m.collided);
  EXPECT_DOUBLE_EQ(m.min_clearance_m, 0.4);
  rec.OnStep(b);
  rec.OnStep(c);
  m = rec.Finish(0, 0, 5, "x", 0);
  EXPECT_TRUE(m.collided);
  EXPECT_DOUBLE_EQ(*m.first_collision_s, 2.4);
  EXPECT_DOUBLE_EQ(m.min_clearance_m, 0.0);
}

TEST(MetricsRecorder, ComfortFromTheSpeedsAtPlanningCycles) {
  MetricsRecorder rec({}, 10.0);
  // 2.0 → 1.8 → 1.4 → 1.4 m/s at 10 Hz: decel 2 and 4 m/s², jerks (−0.2, 0.4)·100
  double t = 0.0;
  for (double v : {2.0, 1.8, 1.4, 1.4}) {
    rec.OnPlan(PlanWith(planner::PlanStatus::kOk, 50, 1), t, v);
    rec.OnTick(v);
    t += 0.1;
  }
  rec.OnGoal(7.5);
  const RunMetrics m = rec.Finish(10.0, 7.5, 5, "x", 0);
  EXPECT_NEAR(m.max_decel_mps2, 4.0, 1e-9);
  EXPECT_NEAR(m.max_brake_decel_mps2, 4.0, 1e-9);  // no contact: all of it was braking
  EXPECT_NEAR(m.rms_jerk_mps3, std::sqrt((20.0 * 20.0 + 40.0 * 40.0) / 2.0), 1e-6);
  EXPECT_DOUBLE_EQ(m.min_speed_mps, 1.4);
  EXPECT_TRUE(m.reached_goal);
  EXPECT_DOUBLE_EQ(*m.time_to_goal_s, 7.5);
}

TEST(MetricsRecorder, BrakingEndsAtTheFirstContact) {
  MetricsRecorder rec({}, 10.0);
  // braking at 2 m/s² until t = 0.2, then the impact at 0.25 s takes 1.2 m/s off at once
  const double speeds[] = {2.0, 1.8, 1.6, 0.4, 0.4};
  StepReport hit;
  hit.first_contact = {0.25};
  hit.min_clearance = {0.0};
  for (int k = 0; k < 5; ++k) {
    rec.OnPlan(PlanWith(planner::PlanStatus::kOk, 50, 1), 0.1 * k, speeds[k]);
    if (k == 2) rec.OnStep(hit);
  }
  const RunMetrics m = rec.Finish(1.0, 0.5, 5, "x", 0);
  EXPECT_TRUE(m.collided);
  EXPECT_NEAR(m.max_decel_mps2, 12.0, 1e-9);       // the impact
  EXPECT_NEAR(m.max_brake_decel_mps2, 2.0, 1e-9);  // the braking before it
}

}  // namespace
}  // namespace ddp::twin
