#include "bridge/vesc/vesc_crc.h"

#include <array>

namespace ddp::bridge {
namespace {

// one table lookup per byte instead of eight shifts: the decoder checks every candidate frame
constexpr std::array<std::uint16_t, 256> MakeTable() {
  std::array<std::uint16_t, 256> table{};
  for (unsigned i = 0; i < 256; ++i) {
    unsigned crc = i << 8;
    for (int bit = 0; bit < 8; ++bit) crc = (crc & 0x8000u) ? (crc << 1) ^ 0x1021u : crc << 1;
    table[i] = static_cast<std::uint16_t>(crc);
  }
  return table;
}

constexpr std::array<std::uint16_t, 256> kTable = MakeTable();

}  // namespace

std::uint16_t Crc16Xmodem(std::span<const std::uint8_t> bytes) {
  std::uint16_t crc = 0;
  for (const std::uint8_t b : bytes) {
    crc = static_cast<std::uint16_t>(kTable[((crc >> 8) ^ b) & 0xFFu] ^ (crc << 8));
  }
  return crc;
}

}  // namespace ddp::bridge
