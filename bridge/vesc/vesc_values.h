#pragma once

/// @file
/// The GET_VALUES reply (vesc-protocol.md, "GET_VALUES reply"): the motor controller's
/// telemetry, whose layout depends on the firmware version that FW_VERSION reports.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ddp::bridge {

/// The GET_VALUES layouts this codec reads and writes.
enum class VescValuesLayout : std::uint8_t {
  kFw3_60,  ///< FW 3.60 to 5.02: 73 bytes, vd and vq last
};

/// Payload size of the FW 3.60–5.02 layout, id included.
inline constexpr std::size_t kVescValuesFw3_60Size = 73;

/// The layout a firmware sends; throws VescUnsupportedFirmware naming the version for any
/// version outside FW 3.60–5.02 (older ones put the fields elsewhere; 5.03+ is not covered).
VescValuesLayout ValuesLayoutFor(std::uint8_t major, std::uint8_t minor);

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
  bool operator==(const VescValues&) const = default;
};

/// Appends the reply's payload (id 4 first) in `layout`, each value scaled and truncated
/// toward zero as the firmware does. Throws std::invalid_argument naming the field if a value
/// is not finite or does not fit its integer field.
void AppendValuesReply(const VescValues& values, VescValuesLayout layout,
                       std::vector<std::uint8_t>& out);
/// The reply's payload (see AppendValuesReply).
std::vector<std::uint8_t> EncodeValuesReply(const VescValues& values, VescValuesLayout layout);

/// Reads a reply in `layout`: VescProtocolError if the id is not 4 or the payload is shorter
/// than the layout; bytes beyond it are ignored (later firmware appends fields).
VescValues DecodeValuesReply(std::span<const std::uint8_t> payload, VescValuesLayout layout);

}  // namespace ddp::bridge
