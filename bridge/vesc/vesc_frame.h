#pragma once

/// @file
/// VESC frames around a payload (vesc-protocol.md, Framing): short `02 len payload crc 03`,
/// long `03 len_hi len_lo payload crc 03`, CRC-16/XMODEM over the payload, high byte first.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ddp::bridge {

/// Start byte of a short frame (one length byte).
inline constexpr std::uint8_t kVescShortStart = 0x02;
/// Start byte of a long frame (two length bytes, big-endian).
inline constexpr std::uint8_t kVescLongStart = 0x03;
/// Stop byte of every frame.
inline constexpr std::uint8_t kVescStop = 0x03;
/// Largest payload from FW 3.48 on (packet.h; older firmware allowed 1024).
inline constexpr std::size_t kVescMaxPayload = 512;
/// Largest payload of a short frame (its length is one byte).
inline constexpr std::size_t kVescMaxShortPayload = 255;
/// Smallest payload the firmware accepts in a long frame.
inline constexpr std::size_t kVescMinLongPayload = 255;
/// Bytes a frame adds to its payload: start, length (1 or 2), CRC (2), stop.
inline constexpr std::size_t kVescShortOverhead = 5;
inline constexpr std::size_t kVescLongOverhead = 6;
/// Longest frame: a 512-byte payload in a long frame.
inline constexpr std::size_t kVescMaxFrame = kVescMaxPayload + kVescLongOverhead;

/// Appends the frame of `payload` to `out`: short for 1..255 bytes, long for 256..512, as the
/// firmware's sender chooses (a long 255-byte frame is legal but never needed). Throws
/// std::invalid_argument for an empty payload or one over 512 bytes.
void AppendVescFrame(std::span<const std::uint8_t> payload, std::vector<std::uint8_t>& out);

/// The frame of `payload` (see AppendVescFrame).
std::vector<std::uint8_t> EncodeVescFrame(std::span<const std::uint8_t> payload);

}  // namespace ddp::bridge
