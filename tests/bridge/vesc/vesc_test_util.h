#pragma once

// Helpers the VESC tests share: hex frames as the protocol document writes them.

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

namespace ddp::bridge::testing {

/// "02 01 04" → {0x02, 0x01, 0x04}.
inline std::vector<std::uint8_t> Hex(const std::string& text) {
  std::vector<std::uint8_t> out;
  std::istringstream in(text);
  std::string byte;
  while (in >> byte) out.push_back(static_cast<std::uint8_t>(std::stoul(byte, nullptr, 16)));
  return out;
}

}  // namespace ddp::bridge::testing
