#pragma once

/// @file
/// The VESC commands the car sends (vesc-protocol.md, "Command ids and scaling"): encoded on
/// the car's side, decoded on the emulator's, so both speak the same bytes.

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <variant>
#include <vector>

namespace ddp::bridge {

/// The command ids this codec speaks (COMM_PACKET_ID in the firmware).
enum class VescCommandId : std::uint8_t {
  kFwVersion = 0,
  kGetValues = 4,
  kSetDuty = 5,
  kSetCurrent = 6,
  kSetCurrentBrake = 7,
  kSetRpm = 8,
  kSetServoPos = 12,
  kAlive = 30,
};

/// The firmware's name of an id ("SET_RPM"), or "unknown".
std::string_view VescCommandName(std::uint8_t id);

/// FW_VERSION request (no fields); the reply is VescFwVersion.
struct VescFwVersionRequest {
  bool operator==(const VescFwVersionRequest&) const = default;
};
/// GET_VALUES request (no fields); the reply is VescValues.
struct VescGetValuesRequest {
  bool operator==(const VescGetValuesRequest&) const = default;
};
/// SET_DUTY: signed duty-cycle fraction, sent as int32 duty × 100000.
struct VescSetDuty {
  double duty = 0.0;
  bool operator==(const VescSetDuty&) const = default;
};
/// SET_CURRENT: motor current (A), sent as int32 A × 1000; 0 A releases the motor.
struct VescSetCurrent {
  double amps = 0.0;
  bool operator==(const VescSetCurrent&) const = default;
};
/// SET_CURRENT_BRAKE: braking current (A), sent as int32 A × 1000.
struct VescSetCurrentBrake {
  double amps = 0.0;
  bool operator==(const VescSetCurrentBrake&) const = default;
};
/// SET_RPM: electrical RPM, int32.
struct VescSetRpm {
  std::int32_t erpm = 0;
  bool operator==(const VescSetRpm&) const = default;
};
/// SET_SERVO_POS: servo position in [0, 1], sent as int16 position × 1000. Does not reset the
/// firmware's command timeout.
struct VescSetServoPos {
  double position = 0.5;
  bool operator==(const VescSetServoPos&) const = default;
};
/// ALIVE: resets the firmware's command timeout, changes nothing else.
struct VescAlive {
  bool operator==(const VescAlive&) const = default;
};

/// One command as it travels from the car to the controller.
using VescCommand =
    std::variant<VescFwVersionRequest, VescGetValuesRequest, VescSetDuty, VescSetCurrent,
                 VescSetCurrentBrake, VescSetRpm, VescSetServoPos, VescAlive>;

/// Appends the command's payload (id first, fields big-endian, scaled and truncated toward
/// zero). Throws std::invalid_argument naming the field if a value is not finite or does not
/// fit its integer field.
void AppendCommandPayload(const VescCommand& command, std::vector<std::uint8_t>& out);
/// Appends the command's whole frame (payload as above).
void AppendCommandFrame(const VescCommand& command, std::vector<std::uint8_t>& out);
/// The command's payload.
std::vector<std::uint8_t> EncodeCommandPayload(const VescCommand& command);
/// The command's whole frame.
std::vector<std::uint8_t> EncodeCommandFrame(const VescCommand& command);

/// The emulator's side: the command in a payload, with values as the firmware reads them (the
/// integer as a float over the scale). Nothing for an id not listed in VescCommandId (the
/// caller ignores it, as the firmware ignores what it does not handle); VescProtocolError for
/// an empty payload or one too short for its id. Bytes beyond the fields are ignored, as the
/// firmware ignores them.
std::optional<VescCommand> DecodeCommand(std::span<const std::uint8_t> payload);

}  // namespace ddp::bridge
