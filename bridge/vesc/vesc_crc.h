#pragma once

/// @file
/// The checksum of VESC frames: CRC-16/XMODEM over the payload (vesc-protocol.md, Framing).

#include <cstdint>
#include <span>

namespace ddp::bridge {

/// CRC-16/XMODEM: polynomial 0x1021, initial value 0, no reflection, no final xor
/// (check value of "123456789": 0x31C3). Frames carry it high byte first.
std::uint16_t Crc16Xmodem(std::span<const std::uint8_t> bytes);

}  // namespace ddp::bridge
