#pragma once

/// @file
/// The vesc_ackermann mapping between vehicle terms (speed, steering angle) and actuator
/// targets (motor ERPM, servo position), with its per-car calibration (vesc-protocol.md).

#include "bridge/core/drive_command.h"

namespace ddp::bridge {

/// Per-car calibration (the car's YAML). Defaults are the typical F1TENTH values.
struct AckermannCalibration {
  double speed_to_erpm_gain = 4614.0;              ///< ERPM per m/s (negative for a reversed motor)
  double speed_to_erpm_offset = 0.0;               ///< ERPM at zero speed
  double steering_angle_to_servo_gain = -1.2135;   ///< servo position per rad
  double steering_angle_to_servo_offset = 0.5304;  ///< servo position for straight ahead
  double servo_min = 0.15;                         ///< lowest servo position sent, in [0, 1]
  double servo_max = 0.85;                         ///< highest servo position sent, in [0, 1]
  double erpm_min = -23250.0;                      ///< lowest ERPM sent (≈ −5 m/s)
  double erpm_max = 23250.0;                       ///< highest ERPM sent (≈ 5 m/s)
  double wheelbase = 0.3302;                       ///< m, front to rear axle (F1TENTH)
  double max_steering_angle = 0.4189;              ///< rad, the most the tracker asks for
};

/// What the motor controller is asked to do: electrical RPM and servo position in [0, 1].
struct ActuatorTargets {
  double erpm = 0.0;
  double servo = 0.5;
};

/// Below this speed (m/s) odometry reports zero, as vesc_to_odom does (ERPM noise at rest).
inline constexpr double kOdometrySpeedDeadBand = 0.05;

/// Throws std::invalid_argument naming the first bad field: any non-finite value, a zero
/// gain, servo_min ≥ servo_max or a servo limit outside [0, 1], erpm_min ≥ erpm_max,
/// or wheelbase ≤ 0.
void Validate(const AckermannCalibration& calibration);

/// erpm = gain·v + offset and servo = gain·δ + offset, each clamped to its limits.
/// Throws std::invalid_argument if the command is not finite (never sent to a motor).
ActuatorTargets ToActuators(const DriveCommand& command, const AckermannCalibration& calibration);

/// Inverse speed map v = (erpm − offset) / gain, forward positive; zero when |v| is below
/// kOdometrySpeedDeadBand.
double SpeedFromErpm(double erpm, const AckermannCalibration& calibration);

/// Inverse steering map δ = (servo − offset) / gain (rad, left positive).
double SteeringFromServo(double servo, const AckermannCalibration& calibration);

}  // namespace ddp::bridge
