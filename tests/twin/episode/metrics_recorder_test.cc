#include "twin/episode/metrics_recorder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>
#include <vector>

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

// a 0.5 × 0.3 m box at (x, y) heading `heading`, moving at (vx, vy)
MovingBox Box(double x, double y, double heading, double vx, double vy, double length = 0.5,
              double width = 0.3) {
  return {{{x, y}, heading, length, width}, {vx, vy}};
}

// the ego at the origin driving +x at `speed`, with `agents`
Traffic Around(double speed, std::vector<MovingBox> agents) {
  return {Box(0.0, 0.0, 0.0, speed, 0.0), std::move(agents)};
}

// n agents far away, standing: no contact could be judged on them, no time-to-collision
Traffic FarAway(size_t n) {
  return Around(1.0, std::vector<MovingBox>(n, Box(0.0, 50.0, 0.0, 0.0, 0.0)));
}

// one contact of agent 0 beginning at t, judged on `traffic`
RunMetrics AfterContact(const Traffic& traffic, double t = 1.0) {
  MetricsRecorder rec({}, 10.0);
  StepReport r;
  r.first_contact = {t};
  r.min_clearance = {0.0};
  rec.OnStep(r, traffic);
  return rec.Finish(0, 0, 5, "x", 0);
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
  rec.OnStep(a, FarAway(2));
  RunMetrics m = rec.Finish(0, 0, 5, "x", 0);
  EXPECT_FALSE(m.collided);
  EXPECT_DOUBLE_EQ(m.min_clearance_m, 0.4);
  rec.OnStep(b, FarAway(2));
  rec.OnStep(c, FarAway(2));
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
    rec.OnTick(v, FarAway(1));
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
    if (k == 2) rec.OnStep(hit, FarAway(1));
  }
  const RunMetrics m = rec.Finish(1.0, 0.5, 5, "x", 0);
  EXPECT_TRUE(m.collided);
  EXPECT_NEAR(m.max_decel_mps2, 12.0, 1e-9);       // the impact
  EXPECT_NEAR(m.max_brake_decel_mps2, 2.0, 1e-9);  // the braking before it
}

TEST(MetricsRecorder, AContactWhileTheEgoIsStoppedIsNotItsFault) {
  // a car drives into the stopped ego's front
  const RunMetrics m = AfterContact(Around(0.04, {Box(0.5, 0.0, M_PI, -1.0, 0.0)}));
  EXPECT_TRUE(m.collided);
  EXPECT_FALSE(m.at_fault_collided);
  EXPECT_EQ(m.at_fault_collisions, 0);
  EXPECT_FALSE(m.first_at_fault_collision_s);
}

TEST(MetricsRecorder, BeingRearEndedIsNotTheEgosFault) {
  // the ego rolls at 1 m/s; a car behind it at 2 m/s runs into its rear
  const RunMetrics m = AfterContact(Around(1.0, {Box(-0.49, 0.02, 0.0, 2.0, 0.0)}));
  EXPECT_TRUE(m.collided);
  EXPECT_FALSE(m.at_fault_collided);
}

TEST(MetricsRecorder, DrivingIntoACrossingAgentIsTheEgosFault) {
  // a pedestrian crossing in front of the moving ego, its front touching the pedestrian
  const RunMetrics m =
      AfterContact(Around(1.5, {Box(0.39, 0.05, M_PI / 2, 0.0, 1.0, 0.3, 0.3)}), 2.5);
  EXPECT_TRUE(m.at_fault_collided);
  EXPECT_EQ(m.at_fault_collisions, 1);
  EXPECT_DOUBLE_EQ(*m.first_at_fault_collision_s, 2.5);
}

TEST(MetricsRecorder, ASideSwipeWhileMovingIsTheEgosFault) {
  // an agent alongside (centre level with the ego's), both moving: no lanes say whose it was
  const RunMetrics m = AfterContact(Around(1.0, {Box(0.1, 0.29, 0.0, 1.2, 0.0)}));
  EXPECT_TRUE(m.at_fault_collided);
}

TEST(MetricsRecorder, AContactIsJudgedWhereItBeginsAndEachAgentCountsOnce) {
  MetricsRecorder rec({}, 10.0);
  StepReport both;
  both.first_contact = {1.0, 1.0};
  both.min_clearance = {0.0, 0.0};
  StepReport none;
  none.first_contact = {std::nullopt, std::nullopt};
  none.min_clearance = {0.1, 0.1};
  const MovingBox ahead = Box(0.5, 0.0, M_PI, 0.0, 0.0);  // standing in front of the ego
  // agent 0 is first touched while the ego is stopped: the contact going on while the ego is
  // pushed is the same contact, still not its fault
  rec.OnStep(both, Around(0.0, {ahead, Box(0.0, 50.0, 0.0, 0.0, 0.0)}));
  rec.OnStep(both, Around(1.0, {ahead, Box(0.0, 50.0, 0.0, 0.0, 0.0)}));
  RunMetrics m = rec.Finish(0, 0, 5, "x", 0);
  EXPECT_FALSE(m.at_fault_collided);
  // apart, then the moving ego hits agent 0 again, and agent 1: two agents at fault
  rec.OnStep(none, FarAway(2));
  StepReport again = both;
  again.first_contact = {2.0, 2.0};
  rec.OnStep(again, Around(1.0, {ahead, ahead}));
  rec.OnStep(none, FarAway(2));
  again.first_contact = {3.0, std::nullopt};
  rec.OnStep(again, Around(1.0, {ahead, ahead}));  // agent 0 a third time: still one agent
  m = rec.Finish(0, 0, 5, "x", 0);
  EXPECT_TRUE(m.at_fault_collided);
  EXPECT_EQ(m.at_fault_collisions, 2);
  EXPECT_DOUBLE_EQ(*m.first_at_fault_collision_s, 2.0);
  EXPECT_DOUBLE_EQ(*m.first_collision_s, 1.0);
}

TEST(MetricsRecorder, AShoveIntoTheAgentAheadIsTheRearEndersDoing) {
  MetricsRecorder rec({}, 10.0);
  const MovingBox behind = Box(-0.49, 0.0, 0.0, 1.5, 0.0);  // running into the ego's rear
  const MovingBox ahead = Box(0.5, 0.0, 0.0, 0.0, 0.0);     // parked in front
  StepReport rear;
  rear.first_contact = {2.0, std::nullopt};
  rear.min_clearance = {0.0, 0.2};
  StepReport both = rear;
  both.first_contact = {2.0, 2.1};
  both.min_clearance = {0.0, 0.0};
  rec.OnStep(rear, Around(0.0, {behind, ahead}));
  rec.OnStep(both, Around(0.8, {behind, ahead}));  // pushed at 0.8 m/s into the parked car
  RunMetrics m = rec.Finish(0, 0, 5, "x", 0);
  EXPECT_TRUE(m.collided);
  EXPECT_FALSE(m.at_fault_collided);
  // once the rear-ender is off it, driving into the parked car again is the ego's own doing
  StepReport ahead_only;
  ahead_only.first_contact = {std::nullopt, std::nullopt};
  ahead_only.min_clearance = {0.3, 0.1};
  rec.OnStep(ahead_only, Around(0.8, {behind, ahead}));
  ahead_only.first_contact = {std::nullopt, 3.0};
  rec.OnStep(ahead_only, Around(0.8, {behind, ahead}));
  m = rec.Finish(0, 0, 5, "x", 0);
  EXPECT_TRUE(m.at_fault_collided);
  EXPECT_DOUBLE_EQ(*m.first_at_fault_collision_s, 3.0);
}

TEST(MetricsRecorder, TheSmallestTimeToCollisionOverTheTicks) {
  MetricsRecorder rec({}, 10.0);
  rec.OnTick(1.0, FarAway(1));
  EXPECT_FALSE(rec.Finish(0, 0, 5, "x", 0).min_time_to_collision_s);  // never within 3 s
  // a standing agent 2.5 m ahead of the ego's front at 1 m/s: 2.5 s; then 1.5 m: 1.5 s
  rec.OnTick(1.0, Around(1.0, {Box(3.0, 0.0, 0.0, 0.0, 0.0)}));
  rec.OnTick(1.0, Around(1.0, {Box(2.0, 0.0, 0.0, 0.0, 0.0)}));
  rec.OnTick(1.0, Around(1.0, {Box(3.0, 0.0, 0.0, 0.0, 0.0)}));
  EXPECT_NEAR(*rec.Finish(0, 0, 5, "x", 0).min_time_to_collision_s, 1.5, 1e-12);
}

}  // namespace
}  // namespace ddp::twin
