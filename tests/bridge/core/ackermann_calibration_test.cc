#include "bridge/core/ackermann_calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace ddp::bridge {
namespace {

TEST(AckermannCalibrationTest, MapsF1tenthNumbers) {
  const AckermannCalibration c;
  EXPECT_NO_THROW(Validate(c));
  const ActuatorTargets straight = ToActuators({1.0, 0.0}, c);
  EXPECT_DOUBLE_EQ(straight.erpm, 4614.0);
  EXPECT_DOUBLE_EQ(straight.servo, 0.5304);
  const ActuatorTargets left = ToActuators({2.5, 0.2}, c);
  EXPECT_DOUBLE_EQ(left.erpm, 11535.0);
  EXPECT_NEAR(left.servo, 0.5304 - 1.2135 * 0.2, 1e-12);  // negative gain: left lowers it
  EXPECT_DOUBLE_EQ(ToActuators({0.0, 0.0}, c).erpm, 0.0);
}

TEST(AckermannCalibrationTest, ClampsServoAndErpmToTheirLimits) {
  const AckermannCalibration c;
  EXPECT_DOUBLE_EQ(ToActuators({0.0, 0.4}, c).servo, 0.15);    // 0.5304 − 0.4854 < servo_min
  EXPECT_DOUBLE_EQ(ToActuators({0.0, -0.4}, c).servo, 0.85);   // 1.0158 > servo_max
  EXPECT_DOUBLE_EQ(ToActuators({6.0, 0.0}, c).erpm, 23250.0);  // 27684 > erpm_max
  EXPECT_DOUBLE_EQ(ToActuators({-6.0, 0.0}, c).erpm, -23250.0);
  EXPECT_DOUBLE_EQ(ToActuators({5.0, 0.0}, c).erpm, 23070.0);  // just inside
}

TEST(AckermannCalibrationTest, InverseMapsRecoverSpeedAndSteering) {
  const AckermannCalibration c;
  EXPECT_DOUBLE_EQ(SpeedFromErpm(4614.0, c), 1.0);
  EXPECT_DOUBLE_EQ(SpeedFromErpm(-9228.0, c), -2.0);
  EXPECT_NEAR(SteeringFromServo(0.5304, c), 0.0, 1e-15);
  EXPECT_NEAR(SteeringFromServo(0.15, c), (0.15 - 0.5304) / -1.2135, 1e-15);
  EXPECT_GT(SteeringFromServo(0.15, c), 0.0);  // servo_min is the left stop
}

TEST(AckermannCalibrationTest, SpeedBelowDeadBandReadsZero) {
  const AckermannCalibration c;
  EXPECT_EQ(SpeedFromErpm(0.049 * 4614.0, c), 0.0);
  EXPECT_EQ(SpeedFromErpm(-0.049 * 4614.0, c), 0.0);
  EXPECT_NEAR(SpeedFromErpm(0.051 * 4614.0, c), 0.051, 1e-12);
}

TEST(AckermannCalibrationTest, OffsetIsSubtractedBeforeTheGain) {
  AckermannCalibration c;
  c.speed_to_erpm_offset = 300.0;
  EXPECT_DOUBLE_EQ(ToActuators({1.0, 0.0}, c).erpm, 4914.0);
  EXPECT_DOUBLE_EQ(SpeedFromErpm(4914.0, c), 1.0);
  EXPECT_EQ(SpeedFromErpm(300.0, c), 0.0);
}

// The ROS 1 and ROS 2 vesc_to_odom disagree on the speed sign; ours is forward positive,
// also for a motor mounted the other way round (negative gain).
TEST(AckermannCalibrationTest, ForwardIsPositiveWhateverTheGainSign) {
  AckermannCalibration reversed;
  reversed.speed_to_erpm_gain = -4614.0;
  const ActuatorTargets t = ToActuators({1.5, 0.0}, reversed);
  EXPECT_DOUBLE_EQ(t.erpm, -6921.0);
  EXPECT_DOUBLE_EQ(SpeedFromErpm(t.erpm, reversed), 1.5);
  const AckermannCalibration normal;
  EXPECT_DOUBLE_EQ(SpeedFromErpm(ToActuators({1.5, 0.0}, normal).erpm, normal), 1.5);
}

TEST(AckermannCalibrationTest, RejectsNonFiniteCommands) {
  const AckermannCalibration c;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ToActuators({nan, 0.0}, c), std::invalid_argument);
  EXPECT_THROW(ToActuators({0.0, std::numeric_limits<double>::infinity()}, c),
               std::invalid_argument);
}

struct BadField {
  std::string field;
  std::function<void(AckermannCalibration&)> spoil;
};

TEST(AckermannCalibrationTest, ValidationNamesTheBadField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<BadField> cases = {
      {"speed_to_erpm_gain", [](AckermannCalibration& c) { c.speed_to_erpm_gain = 0.0; }},
      {"speed_to_erpm_gain", [=](AckermannCalibration& c) { c.speed_to_erpm_gain = nan; }},
      {"speed_to_erpm_offset", [=](AckermannCalibration& c) { c.speed_to_erpm_offset = nan; }},
      {"steering_angle_to_servo_gain",
       [](AckermannCalibration& c) { c.steering_angle_to_servo_gain = 0.0; }},
      {"steering_angle_to_servo_offset",
       [](AckermannCalibration& c) {
         c.steering_angle_to_servo_offset = std::numeric_limits<double>::infinity();
       }},
      {"servo_min", [](AckermannCalibration& c) { c.servo_min = 0.9; }},
      {"servo_min", [](AckermannCalibration& c) { c.servo_min = -0.1; }},
      {"servo_max", [](AckermannCalibration& c) { c.servo_max = 1.2; }},
      {"servo_max", [=](AckermannCalibration& c) { c.servo_max = nan; }},
      {"erpm_min", [](AckermannCalibration& c) { c.erpm_min = c.erpm_max; }},
      {"erpm_max", [=](AckermannCalibration& c) { c.erpm_max = nan; }},
      {"wheelbase", [](AckermannCalibration& c) { c.wheelbase = 0.0; }},
      {"wheelbase", [=](AckermannCalibration& c) { c.wheelbase = nan; }},
  };
  for (const BadField& bad : cases) {
    AckermannCalibration c;
    bad.spoil(c);
    try {
      Validate(c);
      ADD_FAILURE() << "no error for a bad " << bad.field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(bad.field), std::string::npos)
          << "message '" << e.what() << "' does not name " << bad.field;
    }
  }
}

}  // namespace
}  // namespace ddp::bridge
