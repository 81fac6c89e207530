#include "planner/geometry/agent_motion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ddp::planner {
namespace {

TEST(AgentMotionTest, FollowsRouteAndStopsAtItsEnd) {
  const AgentMotion m(Path({{0, 1.2}, {4.5, 1.2}, {5.0, 0.7}, {5.0, -2.0}}),
                      SpeedProfile::Constant(0.7));
  const Pose2 p = m.PoseAt(2.0);
  EXPECT_NEAR(p.x, 1.4, 1e-12);
  EXPECT_NEAR(p.y, 1.2, 1e-12);
  EXPECT_NEAR(p.heading, 0.0, 1e-12);
  const Pose2 end = m.PoseAt(100.0);
  EXPECT_NEAR(end.x, 5.0, 1e-12);
  EXPECT_NEAR(end.y, -2.0, 1e-12);
  EXPECT_NEAR(end.heading, -M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(m.SpeedAt(100.0), 0.0);
  EXPECT_DOUBLE_EQ(m.SpeedAt(1.0), 0.7);
}

}  // namespace
}  // namespace ddp::planner
