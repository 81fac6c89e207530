#pragma once

/// @file
/// The controller's end of the VESC protocol, for emulators (the twin's): decodes command
/// frames from a Transport, holds the motor command the firmware would, applies its command
/// timeout, and answers FW_VERSION and GET_VALUES with values the caller supplies. It knows
/// nothing of physics; the caller turns command() and servo() into actuator inputs.

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "bridge/transport/transport.h"
#include "bridge/vesc/vesc_decoder.h"
#include "bridge/vesc/vesc_fw_version.h"
#include "bridge/vesc/vesc_values.h"

namespace ddp::bridge {

/// The firmware's configuration, defaults as shipped (appconf_default.h, FW 5.02).
struct VescFirmwareOptions {
  VescFwVersion firmware;              ///< what FW_VERSION answers; selects the layout
  double command_timeout = 1.0;        ///< s, timeout_msec; 0 disables the timeout
  double timeout_brake_current = 0.0;  ///< A applied when it fires; 0 releases (coasts)
  double half_frame_timeout = kVescHalfFrameTimeout;  ///< s (FW 3.48–5.02; +∞: none)

  /// `release` as shipped: its FW_VERSION reply (FwVersionOfRelease) and its half-frame
  /// timeout (1 s up to 5.02, none from 5.03); the app configuration's defaults otherwise.
  static VescFirmwareOptions ForRelease(VescRelease release);
};

/// How the motor is driven.
enum class VescControlMode {
  kReleased,      ///< no command yet: the motor is off
  kDuty,          ///< value: duty fraction
  kCurrent,       ///< value: A (0 A releases the motor)
  kCurrentBrake,  ///< value: A of braking (0 A releases the motor)
  kRpm,           ///< value: ERPM
};

/// The motor command in force.
struct VescMotorCommand {
  VescControlMode mode = VescControlMode::kReleased;
  double value = 0.0;
  bool operator==(const VescMotorCommand&) const = default;
};

/// What the model did with the frames it decoded.
struct VescFirmwareCounters {
  std::uint64_t commands = 0;     ///< motor, servo and ALIVE commands applied
  std::uint64_t replies = 0;      ///< FW_VERSION and GET_VALUES answered
  std::uint64_t unknown_ids = 0;  ///< payloads of an id the model does not handle
  std::uint64_t malformed = 0;    ///< payloads too short for their id
  std::uint64_t timeouts = 0;     ///< times the command timeout fired
};

/// A VESC as its peer sees it. Single-threaded; time is the caller's.
class VescFirmwareModel final {
 public:
  /// Throws VescUnsupportedFirmware if the configured firmware has no known GET_VALUES
  /// layout, std::invalid_argument for a negative timeout or non-finite brake current. The
  /// transport must outlive the model.
  explicit VescFirmwareModel(Transport& transport, const VescFirmwareOptions& options = {});

  /// Applies the command timeout due by `now` (s, never decreasing), reads what arrived,
  /// applies every command in order as received at `now`, answers requests (a GET_VALUES reply
  /// of FW 5.03+ carries the timeout and kill-switch bits), then applies the timeout again.
  /// False once the transport has failed (its status says why).
  bool Service(double now);

  /// The values the next GET_VALUES replies carry (the caller's motor model).
  void SetValues(const VescValues& values) { values_ = values; }
  const VescValues& values() const { return values_; }

  /// The motor command in force: after the timeout, SET_CURRENT_BRAKE at
  /// timeout_brake_current.
  const VescMotorCommand& command() const { return command_; }
  /// The servo position in [0, 1] (clamped as servo_simple.c does), nothing before the first
  /// SET_SERVO_POS; the timeout leaves it where it is.
  const std::optional<double>& servo() const { return servo_; }
  /// Whether the command timeout has fired since the last timeout-resetting command (status
  /// bit 0 of a FW 5.03+ GET_VALUES reply).
  bool timed_out() const { return timed_out_; }
  /// Sets the kill switch (status bit 1 of a FW 5.03+ reply): while on, the motor is released
  /// and drive commands do not move it (they still reset the command timeout).
  void SetKillSwitch(bool on);
  bool kill_switch() const { return kill_switch_; }
  const VescFirmwareCounters& counters() const { return counters_; }
  const VescDecoderCounters& decoder_counters() const { return decoder_.counters(); }

 private:
  void Handle(std::span<const std::uint8_t> payload, double now);
  void Drive(VescControlMode mode, double value, double now);
  void ApplyTimeout(double now);
  bool Reply();

  Transport& transport_;
  VescFirmwareOptions options_;
  VescValuesLayout layout_;
  VescDecoder decoder_;
  VescValues values_;
  VescMotorCommand command_;
  std::optional<double> servo_;
  std::optional<double> last_command_;
  bool timed_out_ = false;
  bool kill_switch_ = false;
  VescFirmwareCounters counters_;
  std::vector<std::uint8_t> rx_;
  std::vector<std::uint8_t> tx_;
  std::vector<std::uint8_t> payload_;
};

}  // namespace ddp::bridge
