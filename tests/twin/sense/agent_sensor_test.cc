#include "twin/sense/agent_sensor.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/twin/mujoco_test_fixture.h"

namespace ddp::twin {
namespace {

class AgentSensorTest : public testing::MujocoTest {
 protected:
  World MakeWorld() {
    World w(Models(), Scene("street"),
            {{"ped", AgentKind::kPedestrian, 0.3, 0.3}, {"car", AgentKind::kCar, 0.58, 0.31}});
    w.Reset({0.0, -0.3, 0.0}, 0.0);
    w.SetAgentPose(0, {5.0, 1.0, 0.0});
    w.SetAgentPose(1, {-3.0, 0.3, 3.1});
    return w;
  }
};

TEST_F(AgentSensorTest, WithoutNoiseReportsThePosesAtTheWorldsTime) {
  World w = MakeWorld();
  AgentSensor sensor({0.0, 0.0}, 1);
  const auto obs = sensor.ObserveAll(w);
  ASSERT_EQ(obs.size(), 2u);
  ASSERT_TRUE(obs[0] && obs[1]);
  EXPECT_DOUBLE_EQ(obs[0]->x, w.AgentPose(0).x);
  EXPECT_DOUBLE_EQ(obs[0]->y, w.AgentPose(0).y);
  EXPECT_DOUBLE_EQ(obs[1]->x, w.AgentPose(1).x);
  EXPECT_DOUBLE_EQ(obs[1]->t, w.time());
}

TEST_F(AgentSensorTest, NoiseIsSeededAndCentredOnTheTruth) {
  World w = MakeWorld();
  AgentSensor a({0.05, 0.0}, 7), b({0.05, 0.0}, 7), c({0.05, 0.0}, 8);
  double sum_x = 0.0, sum_sq = 0.0;
  const int n = 2000;
  bool differs = false;
  for (int i = 0; i < n; ++i) {
    const auto oa = a.ObserveAll(w), ob = b.ObserveAll(w), oc = c.ObserveAll(w);
    EXPECT_EQ(oa[0]->x, ob[0]->x);  // same seed, same draws
    EXPECT_EQ(oa[1]->y, ob[1]->y);
    differs = differs || oa[0]->x != oc[0]->x;
    const double e = oa[0]->x - w.AgentPose(0).x;
    sum_x += e;
    sum_sq += e * e;
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(sum_x / n, 0.0, 0.005);
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.05, 0.005);
}

// The speed is what the sensor can difference: its own reported positions, noise and all. A
// standing agent seen with noise has a non-zero speed, and exactly |Δ reported| / Δt.
TEST_F(AgentSensorTest, SpeedIsDifferencedFromTheReportedPositions) {
  World w = MakeWorld();
  AgentSensor sensor({0.05, 0.0}, 3);
  const auto first = sensor.ObserveAll(w);
  EXPECT_EQ(first[0]->speed, 0.0);  // nothing to difference yet
  w.Step(50);
  const auto second = sensor.ObserveAll(w);
  const double dt = second[0]->t - first[0]->t;
  ASSERT_GT(dt, 0.0);
  for (int i = 0; i < 2; ++i) {
    EXPECT_DOUBLE_EQ(second[i]->speed,
                     std::hypot(second[i]->x - first[i]->x, second[i]->y - first[i]->y) / dt);
    EXPECT_GT(second[i]->speed, 0.0);  // the agents stand: all of it is noise
  }
}

TEST_F(AgentSensorTest, HeadingCarriesItsOwnSeededNoise) {
  World w = MakeWorld();
  AgentSensor exact({0.0, 0.0}, 1);
  const auto e = exact.ObserveAll(w);
  ASSERT_TRUE(e[1]->heading.has_value());
  EXPECT_DOUBLE_EQ(*e[1]->heading, w.AgentPose(1).heading);
  AgentSensor noisy({0.0, 0.1}, 5);
  double sum_sq = 0.0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const auto o = noisy.ObserveAll(w);
    EXPECT_EQ(o[0]->x, w.AgentPose(0).x);  // heading noise leaves the position alone
    const double err = std::remainder(*o[1]->heading - w.AgentPose(1).heading, 2.0 * M_PI);
    EXPECT_LE(std::abs(*o[1]->heading), M_PI);  // wrapped
    sum_sq += err * err;
  }
  EXPECT_NEAR(std::sqrt(sum_sq / n), 0.1, 0.01);
}

}  // namespace
}  // namespace ddp::twin
