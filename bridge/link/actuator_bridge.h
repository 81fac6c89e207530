#pragma once

/// @file
/// What the stack calls to drive the car: drive commands go out through the vesc_ackermann
/// mapping to an ActuatorLink, and telemetry comes back as wheel odometry (vesc_to_odom).

#include <optional>

#include "bridge/core/ackermann_calibration.h"
#include "bridge/core/actuator_link.h"
#include "bridge/core/drive_command.h"

namespace ddp::bridge {

/// Converts between vehicle terms and one link's actuator targets and telemetry.
class ActuatorBridge final {
 public:
  /// Validates the calibration (std::invalid_argument naming the field). The link is not
  /// owned and must outlive the bridge.
  ActuatorBridge(const AckermannCalibration& calibration, ActuatorLink& link);

  /// Maps the command to clamped ERPM and servo targets and sends them; throws
  /// std::invalid_argument if the command is not finite.
  void Send(const DriveCommand& command);

  /// Reads every pending telemetry sample in order and integrates the pose through each, from
  /// the origin of the odometry frame at the first; returns the odometry at the newest, or
  /// nothing if no sample was pending.
  /// Throws std::runtime_error if a sample's stamp is older than the previous one's.
  std::optional<Odometry> ReadOdometry();

  /// The most recent odometry, or nothing before the first telemetry sample.
  const std::optional<Odometry>& last_odometry() const { return odometry_; }
  /// The targets most recently sent, or nothing before the first Send.
  const std::optional<ActuatorTargets>& last_targets() const { return targets_; }
  const AckermannCalibration& calibration() const { return calibration_; }

 private:
  void Integrate(const MotorTelemetry& telemetry);

  AckermannCalibration calibration_;
  ActuatorLink& link_;
  std::optional<ActuatorTargets> targets_;
  std::optional<Odometry> odometry_;
};

}  // namespace ddp::bridge
