#include "planner/stack/ego_estimator.h"

#include <gtest/gtest.h>

#include <numbers>

namespace ddp::planner {
namespace {

bridge::Odometry Odo(double stamp, double x, double y, double yaw, double speed) {
  bridge::Odometry o;
  o.stamp = stamp;
  o.x = x;
  o.y = y;
  o.yaw = yaw;
  o.speed = speed;
  return o;
}

TEST(EgoEstimator, HoldsTheStartUntilSomethingIsMeasured) {
  EgoEstimator est({0.0, {1.0, 2.0, 0.3}, 1.5, true});
  const EgoEstimate e = est.Update(0.02, std::nullopt, std::nullopt);
  EXPECT_DOUBLE_EQ(e.pose.x, 1.0);
  EXPECT_DOUBLE_EQ(e.pose.y, 2.0);
  EXPECT_DOUBLE_EQ(e.pose.heading, 0.3);
  EXPECT_DOUBLE_EQ(e.speed, 1.5);
  EXPECT_DOUBLE_EQ(e.stamp, 0.02);
}

TEST(EgoEstimator, AFixSetsThePoseAndOdometryTheSpeed) {
  EgoEstimator est({0.0, {0.0, 0.0, 0.0}, 1.5, true});
  const EgoEstimate e =
      est.Update(0.1, LocalisationFix{0.1, {3.0, -0.3, 0.1}}, Odo(0.1, 9.0, 9.0, 2.0, 1.2));
  EXPECT_DOUBLE_EQ(e.pose.x, 3.0);
  EXPECT_DOUBLE_EQ(e.pose.y, -0.3);
  EXPECT_DOUBLE_EQ(e.pose.heading, 0.1);
  EXPECT_DOUBLE_EQ(e.speed, 1.2);
  // the speed holds when a tick brings no new odometry
  EXPECT_DOUBLE_EQ(est.Update(0.12, std::nullopt, std::nullopt).speed, 1.2);
}

TEST(EgoEstimator, DeadReckonsFromTheLastAnchorInTheMapFrame) {
  // the car starts at (1, 2) facing +y; its odometry frame starts at its own origin facing +x
  EgoEstimator est({0.0, {1.0, 2.0, std::numbers::pi / 2}, 0.0, true});
  est.Update(0.0, std::nullopt, Odo(0.0, 0.0, 0.0, 0.0, 0.0));
  // one metre forward in the odometry frame is one metre along +y on the map
  EgoEstimate e = est.Update(1.0, std::nullopt, Odo(1.0, 1.0, 0.0, 0.0, 1.0));
  EXPECT_NEAR(e.pose.x, 1.0, 1e-12);
  EXPECT_NEAR(e.pose.y, 3.0, 1e-12);
  EXPECT_NEAR(e.pose.heading, std::numbers::pi / 2, 1e-12);
  // a fix re-anchors: odometry moves relative to it from then on
  est.Update(1.1, LocalisationFix{1.1, {5.0, 5.0, 0.0}}, Odo(1.1, 1.1, 0.0, 0.0, 1.0));
  e = est.Update(1.2, std::nullopt, Odo(1.2, 1.2, 0.1, 0.05, 1.0));
  EXPECT_NEAR(e.pose.x, 5.1, 1e-12);
  EXPECT_NEAR(e.pose.y, 5.1, 1e-12);
  EXPECT_NEAR(e.pose.heading, 0.05, 1e-12);
}

}  // namespace
}  // namespace ddp::planner

namespace ddp::planner {
namespace {

TEST(EgoEstimator, ALateFixIsAnchoredWhereTheOdometryWasAtItsStamp) {
  // driving +x at 2 m/s in both frames; the fix is 60 ms old when it arrives
  EgoEstimator est({0.0, {0.0, 0.0, 0.0}, 0.0, true});
  for (int k = 0; k <= 10; ++k) {
    const double t = 0.02 * k;
    std::optional<LocalisationFix> fix;
    if (k == 10) fix = LocalisationFix{t - 0.06, {2.0 * (t - 0.06) + 0.01, 0.0, 0.0}};
    bridge::Odometry o;
    o.stamp = t;
    o.x = 2.0 * t;
    o.speed = 2.0;
    const EgoEstimate e = est.Update(t, fix, o);
    if (k == 10) {
      // the fix (1 cm ahead of odometry then) plus the 12 cm driven since its stamp
      EXPECT_NEAR(e.pose.x, 2.0 * t + 0.01, 1e-12);
    }
  }
}

}  // namespace
}  // namespace ddp::planner
