#include "planner/predict/fit_gate.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "planner/predict/prediction.h"

namespace ddp::planner {
namespace {

TEST(FitGateTest, HysteresisTakesOverAndHandsBackAfterItsCycles) {
  GateParams params;
  params.cycles = 2;
  FitGate gate(params);
  EXPECT_FALSE(gate.Step({20.0, 30.0}));  // one miss
  EXPECT_FALSE(gate.Step({1.0, 30.0}));   // a fit resets the count
  EXPECT_FALSE(gate.Step({20.0, 30.0}));
  EXPECT_TRUE(gate.Step({20.0, 30.0}));  // two misses in a row
  EXPECT_TRUE(gate.Step({10.0, 30.0}));  // between exit and enter: stays
  EXPECT_TRUE(gate.Step({5.0, 30.0}));   // one fit
  EXPECT_FALSE(gate.Step({5.0, 30.0}));  // two: handed back
}

TEST(FitGateTest, TheStatisticIsOffRouteDistanceAndSpeedAcross) {
  const Path route({{0, 0}, {10, 0}});
  GateParams params;
  TrackState on;
  on.x << 3.0, 0.0, 1.0, 0.0;
  on.P = Eigen::Matrix4d::Identity() * 1e-4;
  EXPECT_LT(RouteFitStatistic(route, on, params), 0.01);
  TrackState off = on;
  off.x[1] = 1.0;  // 1 m beside the route: (1 / 0.15)² ≈ 44
  EXPECT_GT(RouteFitStatistic(route, off, params), 40.0);
  TrackState across = on;
  across.x.tail<2>() << 0.0, 1.5;  // on the route, walking across it at 1.5 m/s
  EXPECT_GT(RouteFitStatistic(route, across, params), params.enter);
}

AgentBelief Kerb() {
  const SpeedProfile walk = SpeedProfile::Constant(1.0);
  return AgentBelief("ped", {{"east", 0.5, AgentMotion(Path({{0, 0}, {20, 0}}), walk)},
                             {"north", 0.5, AgentMotion(Path({{0, 0}, {2, 0}, {2, 20}}), walk)}});
}

// An agent that leaves every route (it walks off at 45°) gets the catch-all; when it is back
// on one, the hypothesis takes over again.
TEST(FitGateTest, TheCatchAllTakesOverForAnAgentOffEveryRouteAndHandsBack) {
  AgentBelief belief = Kerb();
  double t = 0.0;
  Eigen::Vector2d p(0.0, 0.0);
  const auto walk = [&](const Eigen::Vector2d& v, int cycles) {
    for (int k = 0; k < cycles; ++k) {
      belief.Update({t, p.x(), p.y(), v.norm()});
      t += 0.1;
      p += 0.1 * v;
    }
  };
  walk({1.0, 0.0}, 10);  // along both routes to x = 1
  EXPECT_FALSE(belief.catch_all());
  // off both, away from the north leg, until the gate takes over
  int off = 0;
  while (!belief.catch_all() && off < 20) {
    walk(Eigen::Vector2d(1.0, -1.0).normalized(), 1);
    ++off;
  }
  ASSERT_TRUE(belief.catch_all());
  const std::vector<double> frozen = belief.probabilities();
  walk(Eigen::Vector2d(1.0, -1.0).normalized(), 5);
  ASSERT_TRUE(belief.catch_all());
  EXPECT_EQ(belief.Futures(), std::vector<int>{2});
  EXPECT_EQ(belief.FutureName(2), "catch_all");
  EXPECT_EQ(belief.FutureProbability(2), 1.0);
  EXPECT_EQ(belief.FutureProbability(0), 0.0);
  EXPECT_FALSE(belief.Uncertain());
  const std::vector<JointFuture> joint = JointFutures({belief});
  ASSERT_EQ(joint.size(), 1u);
  EXPECT_EQ(joint[0].name, "ped=catch_all");
  EXPECT_EQ(joint[0].probability, 1.0);
  // the catch-all holds the observed motion: straight on at the tracked velocity, in its band
  const Horizon h{0.1, 20};
  const std::vector<TimedPose> ahead = belief.Predict(2, t, h);
  const Eigen::Vector2d v = belief.tracker().state().velocity();
  EXPECT_NEAR(ahead[20].pose.x - ahead[0].pose.x, 2.0 * v.x(), 1e-9);
  const RouteBand band = belief.Band(2, t, h);
  EXPECT_GT(band.samples[20].lateral, band.samples[0].lateral);
  EXPECT_LT(band.samples[20].s_lo, band.samples[20].s_hi);
  // frozen while off: the hypotheses come back with the posterior they left with
  EXPECT_EQ(belief.probabilities(), frozen);

  // it walks back to the kerb and along it (east): "east" fits again
  p = Eigen::Vector2d(p.x() + 0.5, 0.0);
  walk({1.0, 0.0}, 20);
  EXPECT_FALSE(belief.catch_all());
  EXPECT_EQ(belief.Futures(), (std::vector<int>{0, 1}));
  EXPECT_EQ(belief.FutureProbability(2), 0.0);
  EXPECT_GT(belief.probabilities()[0], 0.99);  // and the belief learns again
}

TEST(FitGateTest, RejectsBadValues) {
  GateParams zero;
  zero.enter = 0.0;
  EXPECT_THROW(FitGate{zero}, std::invalid_argument);
  GateParams inverted;
  inverted.exit = inverted.enter + 1.0;
  EXPECT_THROW(FitGate{inverted}, std::invalid_argument);
  GateParams none;
  none.cycles = 0;
  EXPECT_THROW(FitGate{none}, std::invalid_argument);
}

}  // namespace
}  // namespace ddp::planner
