#include "planner/stack/autonomy_stack.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace ddp::planner {
namespace {

// A straight road along x (lane y = -0.3) and a pedestrian at x = 6 that either stays on the
// kerb or crosses the lane at 1 m/s (the paper's Fig. 1, small).
StackConfig Config(bool with_pedestrian) {
  StackConfig c(Path({{0.0, -0.3}, {30.0, -0.3}}));
  c.ego_footprint = {0.58, 0.31, 0.165};
  if (with_pedestrian) {
    const AgentMotion stays(Path({{6.0, 1.0}, {6.0, 1.0001}}), SpeedProfile::Constant(0.0));
    const AgentMotion crosses(Path({{6.0, 1.0}, {6.0, -3.0}}), SpeedProfile::Constant(1.0));
    c.agents.push_back({"ped", {{"stays", 0.8, stays}, {"crosses", 0.2, crosses}}, {0.3, 0.3, 0}});
  }
  c.limits = {2.0, -3.0, 1.5, -10.0, 10.0};
  c.weights.v_ref = 2.0;
  c.start = {0.0, {0.0, -0.3, 0.0}, 1.5, true};
  return c;
}

TickInput At(double now, double x, double speed) {
  TickInput in;
  in.now = now;
  in.localisation = LocalisationFix{now, {x, -0.3, 0.0}};
  bridge::Odometry odo;
  odo.stamp = now;
  odo.speed = speed;
  in.odometry = odo;
  return in;
}

TEST(AutonomyStack, PlansAtItsRateAndTracksEveryTick) {
  AutonomyStack stack(Config(false));
  for (int tick = 0; tick < 11; ++tick) {
    EXPECT_EQ(stack.PlansThisTick(), tick % 5 == 0) << tick;
    const bridge::DriveCommand cmd = stack.Tick(At(tick * 0.02, 1.5 * tick * 0.02, 1.5));
    EXPECT_EQ(stack.watch().planned, tick % 5 == 0);
    EXPECT_GT(cmd.speed, 1.4);  // a free road: speed up toward v_ref, never brake
    EXPECT_NEAR(cmd.steering, 0.0, 1e-9);
  }
  EXPECT_EQ(stack.watch().cycles, 3);
  EXPECT_EQ(stack.watch().plan.status, PlanStatus::kOk);
  EXPECT_EQ(stack.solver(), "tree_ipm");
}

TEST(AutonomyStack, PlansFromTheEstimateItIsGiven) {
  AutonomyStack stack(Config(false));
  stack.Tick(At(0.0, 2.5, 1.2));
  EXPECT_NEAR(stack.watch().ego_s, 2.5, 1e-12);
  EXPECT_NEAR(stack.watch().problem.ego.s, 2.5, 1e-12);
  EXPECT_DOUBLE_EQ(stack.watch().problem.ego.v, 1.2);
  EXPECT_DOUBLE_EQ(stack.watch().plan.branches[0].trajectory.s[0], 2.5);
}

TEST(AutonomyStack, KeepsEveryFutureServedAndFollowsTheLikelyOne) {
  AutonomyStack stack(Config(true));
  TickInput in = At(0.0, 0.0, 1.5);
  in.observations = {AgentObservation{0.0, 6.0, 1.0, 0.0}};
  stack.Tick(in);
  const StackWatch& w = stack.watch();
  ASSERT_EQ(w.problem.futures.size(), 2u);
  ASSERT_EQ(w.obstacles.size(), 1u);
  EXPECT_TRUE(w.obstacles[0][0].empty());
  EXPECT_FALSE(w.obstacles[0][1].empty());
  ASSERT_EQ(w.plan.branches.size(), 2u);
  EXPECT_EQ(w.plan.status, PlanStatus::kOk);
  EXPECT_EQ(w.followed_branch, 0);  // "stays" is the more probable future
  EXPECT_EQ(w.plan.branches[1].decisions.size(), 1u);
}

TEST(AutonomyStack, ObservationsMoveTheBeliefs) {
  AutonomyStack stack(Config(true));
  // the pedestrian is seen stepping into the road: "crosses" takes over
  for (int cycle = 0; cycle < 6; ++cycle) {
    const double t = cycle * 0.1;
    for (int k = 0; k < 5; ++k) {
      TickInput in = At(t + k * 0.02, 1.5 * (t + k * 0.02), 1.5);
      if (stack.PlansThisTick()) in.observations = {AgentObservation{in.now, 6.0, 1.0 - t, 1.0}};
      stack.Tick(in);
    }
  }
  EXPECT_GT(stack.beliefs()[0].probabilities()[1], 0.99);
  EXPECT_EQ(stack.watch().followed_branch, 1);
}

TEST(AutonomyStack, RejectsRatesThatDoNotDivide) {
  StackConfig c = Config(false);
  c.rates.plan_rate_hz = 15.0;
  EXPECT_THROW(AutonomyStack{c}, std::invalid_argument);
  c = Config(false);
  c.planner_options.solver = "no_such_backend";
  EXPECT_THROW(AutonomyStack{c}, std::invalid_argument);
}

// Delay compensation: the plan starts one latency ahead, from the estimate rolled through the
// commands sent and not yet acting, and predicts the agents at that time
TEST(AutonomyStack, PlansFromTheStateTheCommandsInFlightLeadTo) {
  StackConfig c = Config(true);
  c.actuation_latency = 0.1;
  AutonomyStack stack(c);
  for (int tick = 0; tick <= 10; ++tick) {
    const double now = tick * 0.02;
    TickInput in = At(now, 1.5 * now, 1.5);
    if (stack.PlansThisTick()) in.observations = {AgentObservation{now, 6.0, 1.0, 0.0}};
    stack.Tick(in);
  }
  const StackWatch& w = stack.watch();
  ASSERT_TRUE(w.planned);  // tick 10: now = 0.2
  EXPECT_NEAR(w.plan_stamp, 0.3, 1e-12);
  // the commands of ticks 5..9 (and the one of tick 4, in force now) are in flight
  ASSERT_EQ(w.in_flight.size(), 6u);
  EXPECT_NEAR(w.in_flight.front().t, 0.08, 1e-12);
  EXPECT_NEAR(w.in_flight.back().t, 0.18, 1e-12);
  CommandQueue q(0.1);
  for (const SentCommand& sent : w.in_flight) q.Push(sent);
  const EgoState x = RollThroughCommands({0.3, 1.5, 0.0}, 0.2, q, c.limits, 0.02);
  EXPECT_DOUBLE_EQ(w.problem.ego.s, x.s);
  EXPECT_DOUBLE_EQ(w.problem.ego.v, x.v);
  EXPECT_GT(w.problem.ego.s, 0.3 + 0.1 * 1.5 - 1e-9);  // commands ≥ 1.5 m/s were in flight
  EXPECT_DOUBLE_EQ(w.plan.branches[0].trajectory.s[0], x.s);
  // tracking asks for the plan's speed when the command acts: one latency ahead
  SpeedPlan followed{w.plan_stamp, 0.1, w.plan.branches[w.followed_branch].trajectory.v};
  EXPECT_NEAR(w.command.speed, PlannedSpeedAt(followed, 0.2 + 0.1 + c.tracking.actuator_lead),
              1e-12);
}

TEST(AutonomyStack, EveryOkPlanLeavesAVerifiedFailsafe) {
  AutonomyStack stack(Config(true));
  TickInput in = At(0.0, 0.0, 1.5);
  in.observations = {AgentObservation{0.0, 6.0, 1.0, 0.0}};
  stack.Tick(in);
  EXPECT_EQ(stack.watch().plan.status, PlanStatus::kOk);
  EXPECT_EQ(stack.watch().plan.stats.failsafe, "verified");
  StackConfig off = Config(true);
  off.failsafe = false;
  AutonomyStack unchecked(off);
  unchecked.Tick(in);
  EXPECT_EQ(unchecked.watch().plan.stats.failsafe, "");
}

TEST(AutonomyStack, RejectsABadLatency) {
  StackConfig c = Config(false);
  c.actuation_latency = -0.1;
  EXPECT_THROW(AutonomyStack{c}, std::invalid_argument);
  c.actuation_latency = std::numeric_limits<double>::infinity();
  EXPECT_THROW(AutonomyStack{c}, std::invalid_argument);
}

}  // namespace
}  // namespace ddp::planner
