#pragma once

/// @file
/// The seam between the bridge and a motor controller link. bridge::VescLink implements it
/// over VESC frames on a Transport: the car's serial device, or (in the twin) a MemoryPipe or
/// pty whose other end is the twin's VESC emulator, so every run speaks the byte protocol.
/// Nothing above this interface knows which transport it talks to.

#include <cstdint>
#include <optional>
#include <string>

#include "bridge/core/ackermann_calibration.h"

namespace ddp::bridge {

/// What a VESC GET_VALUES reply carries that odometry needs (vesc-protocol.md).
///
/// ERPM sign convention (the one place it is written down): `erpm` is the value GET_VALUES
/// reports, passed on unchanged. It has the sign of the SET_RPM that turns the motor the same
/// way, so forward speed is (erpm − speed_to_erpm_offset) / speed_to_erpm_gain with the same
/// signed gain the command side uses (SpeedFromErpm); a link never negates it (the public ROS 1
/// driver's rpm() does, its ROS 2 driver does not).
struct MotorTelemetry {
  double stamp = 0.0;           ///< s; when the sample was taken (the link's clock)
  double erpm = 0.0;            ///< electrical RPM (GET_VALUES offset 23), sign as above
  double servo = 0.5;           ///< servo position in [0, 1]; a VESC does not measure it, so
                                ///< its link echoes the last SET_SERVO_POS it sent
  std::int32_t tachometer = 0;  ///< motor tachometer counts (GET_VALUES offset 45)
  double input_voltage = 0.0;   ///< V (GET_VALUES offset 27)
  double motor_current = 0.0;   ///< A, averaged since the previous poll (GET_VALUES offset 5)
  double input_current = 0.0;   ///< A, averaged since the previous poll (GET_VALUES offset 9)
  double duty = 0.0;            ///< duty cycle, signed fraction (GET_VALUES offset 21)
  std::uint8_t fault_code = 0;  ///< firmware fault code, 0 = none (GET_VALUES offset 53)
};

/// Where a link stands: starting (not yet driving), ready, or down for good.
enum class LinkState {
  kStarting,       ///< waiting for the controller to identify itself; targets are held
  kReady,          ///< targets go out and telemetry comes back
  kFailedToStart,  ///< never became ready (no answer, or an unsupported controller)
  kLost,           ///< was ready, then lost (silence, a transport error); a stop was written
};

/// A stop the controller itself reported (a VESC's GET_VALUES status byte, FW 5.03+).
enum class ControllerStop {
  kNone,            ///< the link went down for a link's reasons (or is up)
  kCommandTimeout,  ///< its command timeout fired: the drive commands stopped reaching it
  kKillSwitch,      ///< its kill switch is active: it will not drive the motor
};

/// A link's state and, when it is down, why (naming the device).
struct LinkStatus {
  LinkState state = LinkState::kReady;
  std::string reason;
  ControllerStop controller_stop = ControllerStop::kNone;  ///< kLost because the controller said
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

  /// The link's state. A link without a failure mode (a test double) is always ready.
  virtual LinkStatus Status() const { return {}; }
};

}  // namespace ddp::bridge
