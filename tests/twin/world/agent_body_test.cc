#include "twin/world/agent_body.h"

#include <gtest/gtest.h>

namespace ddp::twin {
namespace {

TEST(AgentBodyTest, KindsRoundTripThroughTheirScenarioNames) {
  for (const AgentKind k : {AgentKind::kPedestrian, AgentKind::kCar}) {
    EXPECT_EQ(ParseKind(KindName(k)), k);
  }
  EXPECT_EQ(KindName(AgentKind::kPedestrian), "pedestrian");
  EXPECT_FALSE(ParseKind("Pedestrian").has_value());
  EXPECT_FALSE(ParseKind("bike").has_value());
}

TEST(AgentBodyTest, HeightsAreAStandingAdultAndASmallCar) {
  EXPECT_DOUBLE_EQ(BodyHeight(AgentKind::kPedestrian), 1.7);
  EXPECT_DOUBLE_EQ(BodyHeight(AgentKind::kCar), 0.2);
}

}  // namespace
}  // namespace ddp::twin
