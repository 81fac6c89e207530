#pragma once

/// @file
/// What the stack says to the car and what the car says back, in vehicle terms (SI units).
/// Everything below this level (ERPM, servo positions, VESC frames) is the bridge's business.

namespace ddp::bridge {

/// A drive request: speed along the car's heading (m/s, positive forward; the planner never
/// asks for reverse) and the front-wheel steering angle (rad, positive turns left).
struct DriveCommand {
  double speed = 0.0;
  double steering = 0.0;
};

/// Wheel odometry as vesc_to_odom computes it from motor telemetry.
/// Sign convention: `speed` is positive when the car rolls forward, whatever the sign of the
/// calibration's speed_to_erpm_gain (a reversed motor has a negative gain); the pose is the
/// rear axle's in the odometry frame, yaw counter-clockwise from its x axis.
struct Odometry {
  double stamp = 0.0;     ///< time of the telemetry sample it integrates up to (s)
  double speed = 0.0;     ///< m/s, forward positive, zero below the 0.05 m/s dead band
  double steering = 0.0;  ///< rad, from the servo position (left positive)
  double yaw_rate = 0.0;  ///< rad/s, speed · tan(steering) / wheelbase
  double x = 0.0;         ///< m
  double y = 0.0;         ///< m
  double yaw = 0.0;       ///< rad, unwrapped (continuous; not wrapped to (−π, π])
};

}  // namespace ddp::bridge
