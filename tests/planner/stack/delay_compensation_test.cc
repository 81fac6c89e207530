#include "planner/stack/delay_compensation.h"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

namespace ddp::planner {
namespace {

const Limits kLimits{3.0, -3.0, 1.5, -10.0, 10.0};

TEST(CommandQueue, TheCommandActingIsTheNewestOneLatencyOld) {
  CommandQueue q(0.1);
  EXPECT_EQ(q.ActingAt(1.0), nullptr);
  for (int k = 0; k <= 10; ++k) q.Push({k * 0.02, 1.0 + k});
  // sent at 0.1 acts at 0.2 (within the sum's rounding); at 0.25 the one sent at 0.14 acts
  ASSERT_NE(q.ActingAt(0.2), nullptr);
  EXPECT_DOUBLE_EQ(q.ActingAt(0.2)->v, 6.0);
  ASSERT_NE(q.ActingAt(0.25), nullptr);
  EXPECT_DOUBLE_EQ(q.ActingAt(0.25)->v, 8.0);
  // what has acted is forgotten, except the command in force now
  EXPECT_DOUBLE_EQ(q.commands().front().v, 6.0);
  EXPECT_EQ(q.commands().size(), 6u);
}

TEST(CommandQueue, RejectsABadLatency) {
  EXPECT_THROW(CommandQueue{-0.01}, std::invalid_argument);
  EXPECT_THROW(CommandQueue{std::numeric_limits<double>::quiet_NaN()}, std::invalid_argument);
  EXPECT_THROW(CommandQueue{std::numeric_limits<double>::infinity()}, std::invalid_argument);
}

TEST(RollThroughCommands, NoLatencyLeavesTheEstimate) {
  CommandQueue q(0.0);
  q.Push({0.0, 2.0});
  const EgoState x = RollThroughCommands({4.0, 1.0, 0.0}, 0.02, q, kLimits, 0.02);
  EXPECT_EQ(x.s, 4.0);
  EXPECT_EQ(x.v, 1.0);
}

// the commands in flight are what the predicted state has executed: at speed they are held,
// and s grows by their speeds over their time in force
TEST(RollThroughCommands, ExecutesTheCommandsInFlight) {
  CommandQueue q(0.1);
  // sent at 0.00..0.08 (1.0 .. 1.4 m/s); at now = 0.1 they act one after the other
  for (int k = 0; k < 5; ++k) q.Push({k * 0.02, 1.0 + 0.1 * k});
  const EgoState x = RollThroughCommands({10.0, 1.0, 0.0}, 0.1, q, kLimits, 0.02);
  // each step moves toward the command acting at its start by at most a_max · 0.02 = 0.03
  double s = 10.0, v = 1.0;
  for (int k = 0; k < 5; ++k) {
    const double target = 1.0 + 0.1 * k;
    const double next = std::min(target, v + 0.03);
    s += (v + next) / 2 * 0.02;
    v = next;
  }
  EXPECT_NEAR(x.s, s, 1e-12);
  EXPECT_NEAR(x.v, v, 1e-12);
  EXPECT_NEAR(x.a, 1.5, 1e-9);  // still accelerating at a_max
}

TEST(RollThroughCommands, BrakesAtMostAtAMinAndNeverReverses) {
  CommandQueue q(0.2);
  q.Push({0.0, 0.0});
  const EgoState x = RollThroughCommands({0.0, 0.3, 0.0}, 0.2, q, kLimits, 0.02);
  EXPECT_EQ(x.v, 0.0);
  // 0.3 m/s at 3 m/s²: stopped after 0.1 s, 0.015 m (trapezoids are exact here)
  EXPECT_NEAR(x.s, 0.015, 1e-12);
  EXPECT_THROW(RollThroughCommands({0.0, 0.3, 0.0}, 0.2, q, kLimits, 0.0), std::invalid_argument);
}

TEST(RollThroughCommands, WithNothingActingYetTheSpeedHolds) {
  CommandQueue q(0.1);
  q.Push({0.05, 0.0});  // acts at 0.15
  // from 0.04 the steps start at 0.04 .. 0.12: none sees it acting, 1 m/s holds
  EgoState x = RollThroughCommands({0.0, 1.0, 0.0}, 0.04, q, kLimits, 0.02);
  EXPECT_NEAR(x.v, 1.0, 1e-12);
  EXPECT_NEAR(x.s, 0.1, 1e-12);
  // from 0.07 the last step (0.15 .. 0.17) starts as it acts: braking at a_min for 0.02 s
  x = RollThroughCommands({0.0, 1.0, 0.0}, 0.07, q, kLimits, 0.02);
  EXPECT_NEAR(x.v, 1.0 - 3.0 * 0.02, 1e-9);
  EXPECT_NEAR(x.s, 0.08 + (1.0 + 0.94) / 2 * 0.02, 1e-9);
}

}  // namespace
}  // namespace ddp::planner
