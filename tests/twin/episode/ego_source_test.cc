#include "twin/episode/ego_source.h"

#include <gtest/gtest.h>

#include "planner/geometry/path.h"
#include "tests/twin/mujoco_test_fixture.h"
#include "twin/world/world.h"

namespace ddp::twin {
namespace {

class EgoSourceTest : public testing::MujocoTest {
 protected:
  planner::Path path_{std::vector<planner::Point2>{{0.0, -0.3}, {20.0, -0.3}}};
  LocalisationSettings perfect_ = [] {
    LocalisationSettings s;
    s.perfect = true;
    return s;
  }();
};

TEST_F(EgoSourceTest, TheTwinsEgoIsLocalisedAndMeasuredOnThePhysicsPose) {
  World world(Models(), Scene("street"), {});
  world.Reset({3.0, -0.3, 0.0}, 1.0);
  const auto ego = MakeEgoSource(false, path_, perfect_, 1);
  planner::StackWatch last;
  last.ego_s = 17.0;  // not what the twin measures progress on
  const EgoSource::Reading r = ego->Sense(0.0, world.Ego(), last);
  ASSERT_TRUE(r.localisation);
  EXPECT_NEAR(r.localisation->pose.x, 3.0, 1e-9);
  EXPECT_NEAR(r.s, 3.0, 1e-9);
  planner::StackWatch elsewhere;
  elsewhere.ego.pose = {10.0, -0.3, 0.0};
  ego->Mirror(world, elsewhere, 0.0);  // the physics moves the twin's car, not the estimate
  EXPECT_NEAR(world.Ego().pose.x, 3.0, 1e-9);
  EXPECT_EQ(ego->Describe().rfind("odometry + localisation (", 0), 0u) << ego->Describe();
}

TEST_F(EgoSourceTest, ARealCarIsKnownByItsEstimateWhichTheWorldMirrors) {
  World world(Models(), Scene("street"), {});
  world.Reset({3.0, -0.3, 0.0}, 1.0);
  const auto ego = MakeEgoSource(true, path_, perfect_, 1);
  planner::StackWatch last;
  EXPECT_EQ(ego->Sense(0.0, world.Ego(), last).s, 0.0);  // before the first tick: the start
  last.ego_s = 7.5;
  last.ego.pose = {8.0, -0.2, 0.1};
  last.ego.speed = 1.2;
  const EgoSource::Reading r = ego->Sense(0.02, world.Ego(), last);
  EXPECT_FALSE(r.localisation);  // no twin truth to localise a real car from
  EXPECT_EQ(r.s, 7.5);
  ego->Mirror(world, last, 0.1);
  EXPECT_NEAR(world.Ego().pose.x, 8.0, 1e-9);
  EXPECT_NEAR(world.Ego().pose.y, -0.2, 1e-9);
  EXPECT_NEAR(world.Ego().speed, 1.2, 1e-9);
  EXPECT_EQ(ego->Describe(), "odometry from the start pose");
}

}  // namespace
}  // namespace ddp::twin
