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

/// The payload of a short frame ("02 len payload crc crc 03").
inline std::vector<std::uint8_t> ShortFramePayload(const std::vector<std::uint8_t>& frame) {
  return {frame.begin() + 2, frame.begin() + 2 + frame.at(1)};
}

// The test frames of vesc-protocol.md, "FW 5.03 – 7.00" (CRC checked there independently).

/// FW_VERSION 6.05, hw "410", UUID 00..0b, flags 0, empty firmware name, CRC-32 0: 32 bytes.
inline const char* const kFwVersion605Frame =
    "02 20 00 06 05 34 31 30 00 00 01 02 03 04 05 06 07 08 09 0a 0b 00 00 00 00 00 00 00 00 00 "
    "00 00 00 00 66 65 03";
/// FW_VERSION 5.03, same contents: 26 bytes.
inline const char* const kFwVersion503Frame =
    "02 1a 00 05 03 34 31 30 00 00 01 02 03 04 05 06 07 08 09 0a 0b 00 00 00 00 00 00 00 ea cb "
    "03";
/// GET_VALUES, 74 bytes: FET 25.0 °C, motor 30.0 °C, I_motor 1.5 A, I_in 0.5 A, Id 0, Iq 1.5 A,
/// duty 0.1, 5000 ERPM, 16.8 V, 0.01 Ah, 0.17 Wh, tacho 1234 / 5678, fault 0, position 0, id 0,
/// MOSFETs 25.0 °C, vd 0.5 V, vq 1.2 V, status 1.
inline const char* const kGetValues74Frame =
    "02 4a 04 00 fa 01 2c 00 00 00 96 00 00 00 32 00 00 00 00 00 00 00 96 00 64 00 00 13 88 00 "
    "a8 00 00 00 64 00 00 00 00 00 00 06 a4 00 00 00 00 00 00 04 d2 00 00 16 2e 00 00 00 00 00 "
    "00 00 fa 00 fa 00 fa 00 00 01 f4 00 00 04 b0 01 b8 e2 03";

}  // namespace ddp::bridge::testing
