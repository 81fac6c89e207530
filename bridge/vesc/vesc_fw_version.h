#pragma once

/// @file
/// The FW_VERSION reply (vesc-protocol.md, "FW_VERSION reply" and "FW 5.03 – 7.00"): how a
/// VESC identifies itself, and whose version decides the GET_VALUES layout it sends. Later
/// releases append fields; a reader takes each one only if bytes remain, never inferring the
/// version from the length (the hardware and firmware names vary).

#include <array>
#include <compare>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace ddp::bridge {

/// A firmware release, as VESC Tool names it ("6.05": the minor always two digits).
struct VescRelease {
  std::uint8_t major = 6;
  std::uint8_t minor = 5;
  bool operator==(const VescRelease&) const = default;
  // written out: clang-tidy's modernize-use-nullptr misreads a defaulted <=>
  std::strong_ordering operator<=>(const VescRelease& other) const {
    return major != other.major ? major <=> other.major : minor <=> other.minor;
  }
  /// "MAJOR.MM", e.g. "5.02".
  std::string ToString() const;
  /// Reads "MAJOR.MM" (one to three digits, a dot, exactly two digits, each part ≤ 255);
  /// nothing for anything else.
  static std::optional<VescRelease> Parse(std::string_view text);
};

/// A FW_VERSION reply's fields, in wire order. The optional ones are the fields later
/// releases append; each is present only if every field before it is.
struct VescFwVersion {
  std::uint8_t major = 5;
  std::uint8_t minor = 2;
  std::string hardware_name = "410";  ///< zero-terminated on the wire; must hold no '\0'
  std::array<std::uint8_t, 12> uuid{};
  bool pairing_done = false;
  std::uint8_t test_version = 0;   ///< 0 for a release, else a beta (its fields may be partial)
  std::uint8_t hardware_type = 0;  ///< 0 = VESC
  std::uint8_t custom_config = 0;  ///< a flag up to 5.03, the number of custom configs from 6.00
  std::optional<std::uint8_t> phase_filters;  ///< from 5.03
  std::optional<std::uint8_t> hardware_qml;   ///< from 5.03
  std::optional<std::uint8_t> app_qml;        ///< from 5.03
  std::optional<std::uint8_t> nrf_flags;      ///< from 6.00
  std::optional<std::string> firmware_name;   ///< from 6.00, zero-terminated; must hold no '\0'
  std::optional<std::uint32_t> hardware_config_crc;  ///< from 6.05
  bool operator==(const VescFwVersion&) const = default;
  VescRelease release() const { return {major, minor}; }
};

/// What a release's FW_VERSION reply holds with hardware "410", zero UUID and flags, an empty
/// firmware name and CRC 0: the 5.02 fields, then those `release` appends (5.03: three flag
/// bytes, 6.00: NRF flags and the firmware name, 6.05: the hardware-config CRC); 23, 26, 28
/// or 32 bytes.
VescFwVersion FwVersionOfRelease(VescRelease release);

/// Appends the reply's payload (id 0 first): the 5.02 fields, then the optional ones in order
/// up to the first absent one. Throws std::invalid_argument if a name holds a '\0' or an
/// optional field is present after an absent one (the wire cannot say so).
void AppendFwVersionReply(const VescFwVersion& version, std::vector<std::uint8_t>& out);
/// The reply's payload (see AppendFwVersionReply).
std::vector<std::uint8_t> EncodeFwVersionReply(const VescFwVersion& version);

/// Reads a reply. Major and minor are required (VescProtocolError if the payload is not id 0
/// or shorter than 3 bytes); every field after them is read in order only while bytes remain
/// for it whole (older firmware and betas send fewer): a 5.02 field beyond keeps its default,
/// an optional one stays absent; a name without its terminator ends the reading, the name
/// kept. Bytes beyond the last known field (a newer release) are ignored.
VescFwVersion DecodeFwVersionReply(std::span<const std::uint8_t> payload);

}  // namespace ddp::bridge
