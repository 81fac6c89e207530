#include "bridge/link/actuator_bridge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "tests/bridge/link/in_process_link.h"

namespace ddp::bridge {
namespace {

// The world side of a perfect car: telemetry reports exactly the targets it was sent.
MotorTelemetry EchoTargets(const InProcessLink& link, double stamp) {
  MotorTelemetry t;
  t.stamp = stamp;
  t.erpm = link.LatestTargets()->erpm;
  t.servo = link.LatestTargets()->servo;
  return t;
}

TEST(ActuatorBridgeTest, SendMapsTheCommandOntoTheLink) {
  InProcessLink link;
  ActuatorBridge bridge(AckermannCalibration{}, link);
  bridge.Send({1.0, 0.0});
  ASSERT_TRUE(link.LatestTargets().has_value());
  EXPECT_DOUBLE_EQ(link.LatestTargets()->erpm, 4614.0);
  EXPECT_DOUBLE_EQ(link.LatestTargets()->servo, 0.5304);
  EXPECT_EQ(link.targets_sequence(), 1u);
  EXPECT_DOUBLE_EQ(bridge.last_targets()->erpm, 4614.0);
}

TEST(ActuatorBridgeTest, RejectsAnInvalidCalibration) {
  InProcessLink link;
  AckermannCalibration bad;
  bad.servo_min = bad.servo_max;
  EXPECT_THROW(ActuatorBridge(bad, link), std::invalid_argument);
}

TEST(ActuatorBridgeTest, CommandRoundTripsToOdometry) {
  InProcessLink link;
  ActuatorBridge bridge(AckermannCalibration{}, link);
  EXPECT_FALSE(bridge.ReadOdometry().has_value());
  bridge.Send({1.2, 0.1});
  link.PublishTelemetry(EchoTargets(link, 0.0));
  const std::optional<Odometry> odom = bridge.ReadOdometry();
  ASSERT_TRUE(odom.has_value());
  EXPECT_NEAR(odom->speed, 1.2, 1e-12);
  EXPECT_NEAR(odom->steering, 0.1, 1e-12);
  EXPECT_NEAR(odom->yaw_rate, 1.2 * std::tan(0.1) / 0.3302, 1e-12);
  EXPECT_EQ(odom->x, 0.0);                          // the first sample only anchors time
  EXPECT_FALSE(bridge.ReadOdometry().has_value());  // nothing new pending
  EXPECT_TRUE(bridge.last_odometry().has_value());
}

TEST(ActuatorBridgeTest, ClampedSteeringIsWhatOdometryReports) {
  InProcessLink link;
  ActuatorBridge bridge(AckermannCalibration{}, link);
  bridge.Send({1.0, 0.5});  // beyond the servo_min stop
  link.PublishTelemetry(EchoTargets(link, 0.0));
  EXPECT_NEAR(bridge.ReadOdometry()->steering, (0.15 - 0.5304) / -1.2135, 1e-12);
}

TEST(ActuatorBridgeTest, ForwardCommandMovesForwardAlongTheHeading) {
  InProcessLink link;
  ActuatorBridge bridge(AckermannCalibration{}, link);
  bridge.Send({1.0, 0.0});
  for (int k = 0; k <= 50; ++k) link.PublishTelemetry(EchoTargets(link, 0.02 * k));
  const Odometry odom = *bridge.ReadOdometry();
  EXPECT_DOUBLE_EQ(odom.speed, 1.0);
  EXPECT_NEAR(odom.x, 1.0, 1e-12);  // from the frame's origin, along its x axis
  EXPECT_EQ(odom.y, 0.0);
  EXPECT_EQ(odom.yaw, 0.0);
  EXPECT_NEAR(odom.stamp, 1.0, 1e-12);
}

TEST(ActuatorBridgeTest, ReversedMotorStillIntegratesForward) {
  InProcessLink link;
  AckermannCalibration reversed;
  reversed.speed_to_erpm_gain = -4614.0;
  ActuatorBridge bridge(reversed, link);
  bridge.Send({1.0, 0.0});
  EXPECT_LT(link.LatestTargets()->erpm, 0.0);
  link.PublishTelemetry(EchoTargets(link, 0.0));
  link.PublishTelemetry(EchoTargets(link, 0.5));
  const Odometry odom = *bridge.ReadOdometry();
  EXPECT_DOUBLE_EQ(odom.speed, 1.0);
  EXPECT_NEAR(odom.x, 0.5, 1e-12);
}

TEST(ActuatorBridgeTest, ConstantCurvatureDriveTracesTheAnalyticCircle) {
  InProcessLink link;
  const AckermannCalibration c;
  ActuatorBridge bridge(c, link);
  const double v = 1.5;
  const double delta = 0.2;
  bridge.Send({v, delta});
  // what the car really steers: the servo position is a double, so δ round-trips exactly
  const double radius = c.wheelbase / std::tan(delta);
  const double omega = v / radius;
  const double dt = 0.02;
  const int steps = static_cast<int>(std::ceil(2 * M_PI / omega / dt));  // one full turn
  for (int k = 0; k <= steps; ++k) {
    link.PublishTelemetry(EchoTargets(link, k * dt));
    const Odometry odom = *bridge.ReadOdometry();
    const double phase = omega * k * dt;
    ASSERT_NEAR(odom.x, radius * std::sin(phase), 1e-9) << "sample " << k;
    ASSERT_NEAR(odom.y, radius * (1.0 - std::cos(phase)), 1e-9) << "sample " << k;
    ASSERT_NEAR(odom.yaw, phase, 1e-9) << "sample " << k;
  }
}

TEST(ActuatorBridgeTest, LinearSpeedRampIntegratesExactly) {
  InProcessLink link;
  ActuatorBridge bridge(AckermannCalibration{}, link);
  for (int k = 0; k <= 10; ++k) {
    bridge.Send({1.0 + 0.1 * k, 0.0});  // 1 → 2 m/s over 1 s
    link.PublishTelemetry(EchoTargets(link, 0.1 * k));
  }
  EXPECT_NEAR(bridge.ReadOdometry()->x, 1.5, 1e-12);
}

TEST(ActuatorBridgeTest, SpeedInTheDeadBandDoesNotCreep) {
  InProcessLink link;
  ActuatorBridge bridge(AckermannCalibration{}, link);
  bridge.Send({0.04, 0.0});
  for (int k = 0; k <= 100; ++k) link.PublishTelemetry(EchoTargets(link, 0.02 * k));
  const Odometry odom = *bridge.ReadOdometry();
  EXPECT_EQ(odom.speed, 0.0);
  EXPECT_EQ(odom.x, 0.0);
}

TEST(ActuatorBridgeTest, StampGoingBackwardsIsAnError) {
  InProcessLink link;
  ActuatorBridge bridge(AckermannCalibration{}, link);
  bridge.Send({1.0, 0.0});
  link.PublishTelemetry(EchoTargets(link, 1.0));
  link.PublishTelemetry(EchoTargets(link, 0.5));
  EXPECT_THROW(bridge.ReadOdometry(), std::runtime_error);
}

}  // namespace
}  // namespace ddp::bridge
