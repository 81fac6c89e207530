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

}  // namespace
}  // namespace ddp::twin
