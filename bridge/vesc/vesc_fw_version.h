#pragma once

/// @file
/// The FW_VERSION reply (vesc-protocol.md, "FW_VERSION reply"): how a VESC identifies itself,
/// and whose version decides the GET_VALUES layout.

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace ddp::bridge {

/// A FW_VERSION reply's fields, in wire order.
struct VescFwVersion {
  std::uint8_t major = 5;
  std::uint8_t minor = 2;
  std::string hardware_name = "410";  ///< zero-terminated on the wire; must hold no '\0'
  std::array<std::uint8_t, 12> uuid{};
  bool pairing_done = false;
  std::uint8_t test_version = 0;   ///< 0 for a release
  std::uint8_t hardware_type = 0;  ///< 0 = VESC
  bool custom_config = false;
  bool operator==(const VescFwVersion&) const = default;
};

/// Appends the reply's payload (id 0 first): 23 bytes for hardware "410". Throws
/// std::invalid_argument if the hardware name holds a '\0'.
void AppendFwVersionReply(const VescFwVersion& version, std::vector<std::uint8_t>& out);
/// The reply's payload (see AppendFwVersionReply).
std::vector<std::uint8_t> EncodeFwVersionReply(const VescFwVersion& version);

/// Reads a reply. Major and minor are required (VescProtocolError if the payload is not id 0
/// or shorter than 3 bytes); the fields after them are read as far as the payload goes (older
/// firmware sends fewer) and keep their defaults (empty name, zeros) beyond.
VescFwVersion DecodeFwVersionReply(std::span<const std::uint8_t> payload);

}  // namespace ddp::bridge
