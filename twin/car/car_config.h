#pragma once

/// @file
/// The car's calibration file (models/car.yaml): the bridge's vesc_ackermann numbers, what the
/// real hardware does with ERPM and servo commands (the twin's VESC + servo emulation), and the
/// body geometry the planner needs (vesc-protocol.md, "vesc_ackermann mapping").

#include <filesystem>

#include "bridge/ackermann_calibration.h"

namespace ddp::twin {

/// vesc_ackermann calibration, as the bridge takes it (the file's `erpm_limit` L becomes
/// erpm_min = −L, erpm_max = L).
using CarCalibration = bridge::AckermannCalibration;

/// What the car does with a command: the motor, drive train and steering linkage.
struct CarHardware {
  int motor_pole_pairs = 0;         ///< ERPM = mechanical rpm · pole pairs
  double gear_ratio = 0.0;          ///< motor turns per wheel turn
  double wheel_radius = 0.0;        ///< m
  double erpm_limit = 0.0;          ///< firmware limit on |ERPM|
  double motor_kv = 0.0;            ///< rpm per volt
  double motor_current_max = 0.0;   ///< A
  double servo_center = 0.0;        ///< servo position of straight wheels
  double servo_rad_per_unit = 0.0;  ///< steering angle per servo unit (rad, ≠ 0)
  double max_steering_angle = 0.0;  ///< rad, where the linkage stops
  double steering_rate = 0.0;       ///< rad/s, servo no-load slew rate
};

/// The body as the planner sees it.
struct CarGeometry {
  double footprint_length = 0.0;     ///< m
  double footprint_width = 0.0;      ///< m
  double rear_axle_to_centre = 0.0;  ///< m, rear axle forward to the footprint centre
  double track = 0.0;                ///< m
};

/// All of models/car.yaml.
struct CarConfig {
  CarCalibration calibration;
  /// calibration.actuation_latency_s: command to motion (s, in [0, 0.5]), measured on the
  /// stand (models/README.md). The stack plans for it; the twin's VESC emulates it by default.
  double actuation_latency_s = 0.0;
  CarHardware hardware;
  CarGeometry geometry;
};

/// Parses and validates a car YAML; InputError names the file and field.
CarConfig LoadCarConfig(const std::filesystem::path& file);

/// VESC speed loop set point: the wheel surface speed (m/s) a SET_RPM command asks for, with
/// |ERPM| clamped to the firmware limit.
double SurfaceSpeedForErpm(const CarHardware& hw, double erpm);

/// ERPM the motor turns at for a wheel surface speed (m/s): the VESC's measured ERPM.
double ErpmForSurfaceSpeed(const CarHardware& hw, double surface_speed);

/// Steering angle (rad) the servo and linkage hold for a SET_SERVO_POS position (clamped to
/// [0, 1], then to ±max_steering_angle).
double SteeringForServo(const CarHardware& hw, double servo);

/// Largest tractive force at the tyres (N): motor current limit · Kt · gear ratio / radius.
double TractiveForceLimit(const CarHardware& hw);

}  // namespace ddp::twin
