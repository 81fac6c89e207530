#include "planner/control/tracking_controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace ddp::planner {
namespace {

// A circle of radius r about (0, r), counter-clockwise from the origin, as a fine polyline.
Path Circle(double r, double turns, int points) {
  std::vector<Point2> p;
  for (int i = 0; i < points; ++i) {
    const double phi = 2 * M_PI * turns * i / (points - 1);
    p.emplace_back(r * std::sin(phi), r - r * std::cos(phi));
  }
  return Path(std::move(p));
}

// Kinematic bicycle about the rear axle, one control period with the steering held.
void Drive(Pose2* pose, double v, double steering, double wheelbase, double dt) {
  // sub-steps keep the integration error far below what the tests compare
  const int sub = 10;
  for (int i = 0; i < sub; ++i) {
    pose->x += v * std::cos(pose->heading) * dt / sub;
    pose->y += v * std::sin(pose->heading) * dt / sub;
    pose->heading += v * std::tan(steering) / wheelbase * dt / sub;
  }
}

TEST(TrackingControllerTest, OnAStraightPathSteersStraight) {
  const TrackingController tracker(Path({{0, 0}, {10, 0}}));
  EXPECT_EQ(tracker.Steering({2.0, 0.0, 0.0}, 1.5), 0.0);
  EXPECT_EQ(tracker.Steering({9.9, 0.0, 0.0}, 3.0), 0.0);  // the goal lies past the end
}

TEST(TrackingControllerTest, LookaheadGrowsWithSpeedAboveItsFloor) {
  const TrackingController tracker(Path({{0, 0}, {10, 0}}));
  EXPECT_DOUBLE_EQ(tracker.Lookahead(0.0), 0.6);
  EXPECT_DOUBLE_EQ(tracker.Lookahead(1.0), 0.6);
  EXPECT_DOUBLE_EQ(tracker.Lookahead(2.0), 1.0);
  EXPECT_DOUBLE_EQ(tracker.Lookahead(-1.0), 0.6);
}

TEST(TrackingControllerTest, OnAnArcSteersItsCurvature) {
  const double r = 2.0;
  const TrackingController tracker(Circle(r, 0.75, 3001));
  const double expected = std::atan(0.3302 / r);
  // on the circle, tangent to it: pure pursuit's circle is the path itself
  const double phi = 1.0;
  const Pose2 on{r * std::sin(phi), r - r * std::cos(phi), phi};
  EXPECT_NEAR(tracker.Steering(on, 1.0), expected, 1e-5);
  EXPECT_NEAR(tracker.Steering(on, 2.0), expected, 1e-5);
}

TEST(TrackingControllerTest, ConvergesOntoAnArcFromAnOffset) {
  const double r = 2.0;
  const TrackingParams params;
  const TrackingController tracker(Circle(r, 0.9, 3001), params);
  Pose2 pose{0.0, -0.25, 0.0};  // 0.25 m outside the circle
  const double v = 1.5;
  double steering = 0.0;
  for (int k = 0; k < 250; ++k) {  // 5 s at 50 Hz: 7.5 m of a 11.3 m arc
    steering = tracker.Steering(pose, v);
    Drive(&pose, v, steering, params.wheelbase, 0.02);
  }
  const double radial = std::hypot(pose.x, pose.y - r) - r;
  EXPECT_LT(std::abs(radial), 2e-3);
  EXPECT_NEAR(steering, std::atan(params.wheelbase / r), 5e-4);
}

TEST(TrackingControllerTest, CorrectsALateralOffset) {
  const TrackingParams params;
  const TrackingController tracker(Path({{0, 0}, {30, 0}}), params);
  Pose2 pose{0.0, 0.3, 0.0};  // 0.3 m left of the path
  const double v = 1.5;
  EXPECT_LT(tracker.Steering(pose, v), 0.0);  // steer right, towards it
  double overshoot = 0.0;
  for (int k = 0; k < 500; ++k) {
    Drive(&pose, v, tracker.Steering(pose, v), params.wheelbase, 0.02);
    overshoot = std::max(overshoot, -pose.y);
  }
  EXPECT_LT(std::abs(pose.y), 1e-3);
  EXPECT_LT(std::abs(pose.heading), 1e-3);
  EXPECT_LT(overshoot, 0.03);  // ζ ≈ 0.7 for ld ∝ v: a few percent
}

TEST(TrackingControllerTest, ClampsSteeringToTheCarsLimit) {
  const TrackingController tracker(Path({{0, 0}, {10, 0}}));
  EXPECT_DOUBLE_EQ(tracker.Steering({5.0, 0.5, 0.0}, 1.0), -0.4189);       // atan(−0.54) uncut
  EXPECT_DOUBLE_EQ(tracker.Steering({5.0, 0.0, -M_PI / 2}, 1.0), 0.4189);  // path on its left
}

TEST(TrackingControllerTest, InterpolatesThePlannedSpeed) {
  SpeedPlan plan;
  plan.stamp = 10.0;
  plan.dt = 0.1;
  plan.v = Eigen::VectorXd::LinSpaced(4, 1.0, 1.6);  // 1.0, 1.2, 1.4, 1.6
  EXPECT_NEAR(PlannedSpeedAt(plan, 10.0), 1.0, 1e-12);
  EXPECT_NEAR(PlannedSpeedAt(plan, 10.15), 1.3, 1e-12);
  EXPECT_NEAR(PlannedSpeedAt(plan, 10.3), 1.6, 1e-12);
  EXPECT_EQ(PlannedSpeedAt(plan, 9.0), 1.0);   // before the plan: its first step
  EXPECT_EQ(PlannedSpeedAt(plan, 20.0), 1.6);  // after it: held
  const TrackingController tracker(Path({{0, 0}, {10, 0}}));
  // 0.13 s after the plan plus the 0.05 s lead: step 1.8
  const TrackingCommand c = tracker.Command({1.0, 0.0, 0.0}, 1.2, plan, 10.13);
  EXPECT_NEAR(c.speed, 1.36, 1e-12);
  EXPECT_EQ(c.steering, 0.0);
}

TEST(TrackingControllerTest, SpeedCommandIsNeverNegative) {
  SpeedPlan plan;
  plan.v = Eigen::VectorXd::Constant(3, -1e-5);
  const TrackingController tracker(Path({{0, 0}, {10, 0}}));
  EXPECT_EQ(tracker.Command({0, 0, 0}, 0.0, plan, 0.0).speed, 0.0);
}

TEST(TrackingControllerTest, RejectsBadInput) {
  TrackingParams params;
  params.max_steering = 2.0;
  EXPECT_THROW(TrackingController(Path({{0, 0}, {1, 0}}), params), std::invalid_argument);
  params = TrackingParams{};
  params.lookahead_min = 0.0;
  EXPECT_THROW(TrackingController(Path({{0, 0}, {1, 0}}), params), std::invalid_argument);
  SpeedPlan empty;
  EXPECT_THROW(PlannedSpeedAt(empty, 0.0), std::invalid_argument);
  SpeedPlan bad_dt;
  bad_dt.v = Eigen::VectorXd::Ones(2);
  bad_dt.dt = 0.0;
  EXPECT_THROW(PlannedSpeedAt(bad_dt, 0.0), std::invalid_argument);
  const TrackingController tracker(Path({{0, 0}, {10, 0}}));
  EXPECT_THROW(tracker.Steering({std::numeric_limits<double>::quiet_NaN(), 0, 0}, 1.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace ddp::planner
