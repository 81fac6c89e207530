#include "bridge/link/actuator_bridge.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ddp::bridge {

ActuatorBridge::ActuatorBridge(const AckermannCalibration& calibration, ActuatorLink& link)
    : calibration_(calibration), link_(link) {
  Validate(calibration_);
}

void ActuatorBridge::Send(const DriveCommand& command) {
  targets_ = ToActuators(command, calibration_);
  link_.SendTargets(*targets_);
}

std::optional<Odometry> ActuatorBridge::ReadOdometry() {
  bool any = false;
  while (const std::optional<MotorTelemetry> telemetry = link_.PollTelemetry()) {
    Integrate(*telemetry);
    any = true;
  }
  if (!any) return std::nullopt;
  return odometry_;
}

void ActuatorBridge::Integrate(const MotorTelemetry& telemetry) {
  Odometry next;
  next.stamp = telemetry.stamp;
  next.speed = SpeedFromErpm(telemetry.erpm, calibration_);
  next.steering = SteeringFromServo(telemetry.servo, calibration_);
  next.yaw_rate = next.speed * std::tan(next.steering) / calibration_.wheelbase;
  if (!odometry_) {
    // the first sample only anchors the time base (at the frame's origin): no interval yet
    odometry_ = next;
    return;
  }
  const Odometry& prev = *odometry_;
  const double dt = telemetry.stamp - prev.stamp;
  if (!(dt >= 0.0)) {
    throw std::runtime_error("telemetry stamp " + std::to_string(telemetry.stamp) +
                             " is older than the previous one, " + std::to_string(prev.stamp));
  }
  // trapezoid in the inputs (second-order when speed changes), then the exact arc for them
  const double v = 0.5 * (prev.speed + next.speed);
  const double half_turn = 0.25 * (prev.yaw_rate + next.yaw_rate) * dt;
  const double sinc = std::abs(half_turn) < 1e-6 ? 1.0 - half_turn * half_turn / 6.0
                                                 : std::sin(half_turn) / half_turn;
  const double chord = v * dt * sinc;
  next.x = prev.x + chord * std::cos(prev.yaw + half_turn);
  next.y = prev.y + chord * std::sin(prev.yaw + half_turn);
  next.yaw = prev.yaw + 2.0 * half_turn;
  odometry_ = next;
}

}  // namespace ddp::bridge
