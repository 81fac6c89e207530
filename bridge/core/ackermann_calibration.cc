#include "bridge/core/ackermann_calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ddp::bridge {
namespace {

void RequireFinite(double value, const char* field) {
  if (!std::isfinite(value)) {
    throw std::invalid_argument(std::string("calibration ") + field + " must be finite");
  }
}

}  // namespace

void Validate(const AckermannCalibration& c) {
  RequireFinite(c.speed_to_erpm_gain, "speed_to_erpm_gain");
  RequireFinite(c.speed_to_erpm_offset, "speed_to_erpm_offset");
  RequireFinite(c.steering_angle_to_servo_gain, "steering_angle_to_servo_gain");
  RequireFinite(c.steering_angle_to_servo_offset, "steering_angle_to_servo_offset");
  RequireFinite(c.servo_min, "servo_min");
  RequireFinite(c.servo_max, "servo_max");
  RequireFinite(c.erpm_min, "erpm_min");
  RequireFinite(c.erpm_max, "erpm_max");
  RequireFinite(c.wheelbase, "wheelbase");
  RequireFinite(c.max_steering_angle, "max_steering_angle");
  // a zero gain makes the inverse map (odometry) undefined
  if (c.speed_to_erpm_gain == 0.0) {
    throw std::invalid_argument("calibration speed_to_erpm_gain must not be zero");
  }
  if (c.steering_angle_to_servo_gain == 0.0) {
    throw std::invalid_argument("calibration steering_angle_to_servo_gain must not be zero");
  }
  if (c.servo_min < 0.0 || c.servo_min > 1.0) {
    throw std::invalid_argument("calibration servo_min must lie in [0, 1]");
  }
  if (c.servo_max < 0.0 || c.servo_max > 1.0) {
    throw std::invalid_argument("calibration servo_max must lie in [0, 1]");
  }
  if (c.servo_min >= c.servo_max) {
    throw std::invalid_argument("calibration servo_min must be below servo_max");
  }
  if (c.erpm_min >= c.erpm_max) {
    throw std::invalid_argument("calibration erpm_min must be below erpm_max");
  }
  if (c.wheelbase <= 0.0) {
    throw std::invalid_argument("calibration wheelbase must be positive");
  }
}

ActuatorTargets ToActuators(const DriveCommand& command, const AckermannCalibration& c) {
  if (!std::isfinite(command.speed)) {
    throw std::invalid_argument("drive command speed must be finite");
  }
  if (!std::isfinite(command.steering)) {
    throw std::invalid_argument("drive command steering must be finite");
  }
  const double erpm = c.speed_to_erpm_gain * command.speed + c.speed_to_erpm_offset;
  const double servo =
      c.steering_angle_to_servo_gain * command.steering + c.steering_angle_to_servo_offset;
  return {std::clamp(erpm, c.erpm_min, c.erpm_max), std::clamp(servo, c.servo_min, c.servo_max)};
}

double SpeedFromErpm(double erpm, const AckermannCalibration& c) {
  // dividing by the same signed gain the command used keeps forward positive (the public
  // driver's ROS 1 and ROS 2 branches disagree on this sign)
  const double v = (erpm - c.speed_to_erpm_offset) / c.speed_to_erpm_gain;
  return std::abs(v) < kOdometrySpeedDeadBand ? 0.0 : v;
}

double SteeringFromServo(double servo, const AckermannCalibration& c) {
  return (servo - c.steering_angle_to_servo_offset) / c.steering_angle_to_servo_gain;
}

}  // namespace ddp::bridge
