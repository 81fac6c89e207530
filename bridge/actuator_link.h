#pragma once

/// @file
/// The transport-level seam between the bridge and a motor controller. The VESC link
/// implements it over protocol frames on a serial device; the twin's emulator implements
/// it in process. Nothing above this interface knows which one it talks to.

#include <cstdint>
#include <optional>

#include "bridge/ackermann_calibration.h"

namespace ddp::bridge {

/// What a VESC GET_VALUES reply carries that odometry needs (vesc-protocol.md).
struct MotorTelemetry {
  double stamp = 0.0;           ///< s; when the sample was taken (the link's clock)
  double erpm = 0.0;            ///< electrical RPM (GET_VALUES offset 23)
  double servo = 0.5;           ///< servo position in [0, 1]; a VESC does not measure it, so
                                ///< its link echoes the last SET_SERVO_POS it sent
  std::int32_t tachometer = 0;  ///< motor tachometer counts (GET_VALUES offset 45)
  double input_voltage = 0.0;   ///< V (GET_VALUES offset 27)
};

/// A connection to a motor controller that takes actuator targets and yields telemetry.
class ActuatorLink {
 public:
  ActuatorLink() = default;
  ActuatorLink(const ActuatorLink&) = delete;
  ActuatorLink& operator=(const ActuatorLink&) = delete;
  virtual ~ActuatorLink() = default;

  /// Sends one set of targets (the controller holds them until the next; a VESC stops the
  /// motor if none arrives within its command timeout, so send every control cycle).
  virtual void SendTargets(const ActuatorTargets& targets) = 0;

  /// The oldest telemetry sample not yet read, or nothing when none is pending.
  virtual std::optional<MotorTelemetry> PollTelemetry() = 0;
};

}  // namespace ddp::bridge
