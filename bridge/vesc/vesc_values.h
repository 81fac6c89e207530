#pragma once

/// @file
/// The GET_VALUES reply (vesc-protocol.md, "GET_VALUES reply" and "FW 5.03 – 7.00"): the
/// motor controller's telemetry. Offsets 1–72 are the same from FW 3.60 through 7.00; 5.03
/// appends a status byte. A reply is read by its length, never by the version.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ddp::bridge {

/// The GET_VALUES layouts this codec writes (an emulator's choice, by release).
enum class VescValuesLayout : std::uint8_t {
  kFw3_60,  ///< FW 3.60 to 5.02 (and early 5.03 betas): 73 bytes, vd and vq last
  kFw5_03,  ///< FW 5.03 to 7.00: 74 bytes, the status byte last
};

/// Payload size of the FW 3.60–5.02 layout, id included: the fields every supported release
/// sends.
inline constexpr std::size_t kVescValuesFw3_60Size = 73;
/// Payload size of the FW 5.03–7.00 layout, id included (offset 73: the status byte).
inline constexpr std::size_t kVescValuesFw5_03Size = 74;

/// Status byte bits (FW 5.03+, offset 73).
inline constexpr std::uint8_t kVescStatusTimeout = 1u << 0;     ///< command timeout active
inline constexpr std::uint8_t kVescStatusKillSwitch = 1u << 1;  ///< kill switch active

/// The highest fault code each release defines: 26 in 5.03, 29 in 6.00, 33 in 7.00. A code
/// above kVescKnownFaultCodes is accepted all the same (a newer release's).
inline constexpr std::uint8_t kVescKnownFaultCodes = 33;

/// The releases whose GET_VALUES this codec reads: FW 3.60 to 7.00 (vesc-protocol.md).
inline constexpr const char* kVescSupportedReleases = "FW 3.60 to 7.00";

/// The layout a release sends; throws VescUnsupportedFirmware naming the version for any
/// version outside FW 3.60–7.00 (older ones put the fields elsewhere; a newer one is not
/// known to keep them).
VescValuesLayout ValuesLayoutFor(std::uint8_t major, std::uint8_t minor);

/// A fault code as a report names it: "fault code 5", or "fault code 40 (not defined up to
/// FW 7.00)" above kVescKnownFaultCodes.
std::string VescFaultText(std::uint8_t code);

/// A GET_VALUES reply's fields in SI units (scales as in the protocol table).
struct VescValues {
  double temp_fet = 0.0;            ///< °C
  double temp_motor = 0.0;          ///< °C
  double motor_current = 0.0;       ///< A, averaged since the previous poll
  double input_current = 0.0;       ///< A, averaged
  double id = 0.0;                  ///< A, averaged
  double iq = 0.0;                  ///< A, averaged
  double duty = 0.0;                ///< signed fraction
  std::int32_t erpm = 0;            ///< electrical RPM
  double input_voltage = 0.0;       ///< V
  double amp_hours = 0.0;           ///< Ah drawn
  double amp_hours_charged = 0.0;   ///< Ah charged
  double watt_hours = 0.0;          ///< Wh drawn
  double watt_hours_charged = 0.0;  ///< Wh charged
  std::int32_t tachometer = 0;      ///< counts
  std::int32_t tachometer_abs = 0;  ///< counts, absolute
  std::uint8_t fault_code = 0;      ///< 0 = none
  double pid_pos = 0.0;             ///< degrees
  std::uint8_t controller_id = 0;
  double temp_mos1 = 0.0;  ///< °C
  double temp_mos2 = 0.0;  ///< °C
  double temp_mos3 = 0.0;  ///< °C
  double vd = 0.0;         ///< V, averaged
  double vq = 0.0;         ///< V, averaged
  /// FW 5.03+: kVescStatusTimeout, kVescStatusKillSwitch; absent in a 73-byte reply.
  std::optional<std::uint8_t> status;
  bool operator==(const VescValues&) const = default;
};

/// Appends the reply's payload (id 4 first) in `layout`, each value scaled and truncated
/// toward zero as the firmware does; kFw5_03 ends with `status` (0 if absent), kFw3_60 leaves
/// it out. Throws std::invalid_argument naming the field if a value is not finite or does not
/// fit its integer field.
void AppendValuesReply(const VescValues& values, VescValuesLayout layout,
                       std::vector<std::uint8_t>& out);
/// The reply's payload (see AppendValuesReply).
std::vector<std::uint8_t> EncodeValuesReply(const VescValues& values, VescValuesLayout layout);

/// Reads a reply by its length: VescProtocolError if the id is not 4 or the payload is shorter
/// than 73 bytes; a 74th byte is the status (absent in a 73-byte reply); bytes beyond are
/// ignored (a later release's).
VescValues DecodeValuesReply(std::span<const std::uint8_t> payload);

}  // namespace ddp::bridge
