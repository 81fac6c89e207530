#pragma once

/// @file
/// Big-endian field writing and reading for the VESC messages (the firmware's buffer.c), with
/// its scaling: a value times its scale, truncated toward zero.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "bridge/vesc/vesc_errors.h"

namespace ddp::bridge::internal {

inline void AppendU8(std::vector<std::uint8_t>& out, std::uint8_t v) { out.push_back(v); }

inline void AppendI16(std::vector<std::uint8_t>& out, std::int16_t v) {
  const auto u = static_cast<std::uint16_t>(v);
  out.push_back(static_cast<std::uint8_t>(u >> 8));
  out.push_back(static_cast<std::uint8_t>(u & 0xFFu));
}

inline void AppendI32(std::vector<std::uint8_t>& out, std::int32_t v) {
  const auto u = static_cast<std::uint32_t>(v);
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(u >> shift));
}

/// value · scale truncated toward zero as the integer type T; throws std::invalid_argument
/// naming `field` when it is not finite or does not fit (never silently wrapped).
template <typename T>
T Scaled(double value, double scale, const char* field) {
  const double t = std::trunc(value * scale);
  if (!(t >= static_cast<double>(std::numeric_limits<T>::min()) &&
        t <= static_cast<double>(std::numeric_limits<T>::max()))) {
    throw std::invalid_argument(std::string("VESC ") + field + " " + std::to_string(value) +
                                " is not finite or out of its field's range");
  }
  return static_cast<T>(t);
}

/// Reads big-endian fields in order; the caller checks the size first.
class ByteReader {
 public:
  explicit ByteReader(std::span<const std::uint8_t> bytes, std::size_t pos = 0)
      : bytes_(bytes), pos_(pos) {}
  std::uint8_t U8() { return bytes_[pos_++]; }
  std::int16_t I16() {
    const auto u = static_cast<std::uint16_t>((bytes_[pos_] << 8) | bytes_[pos_ + 1]);
    pos_ += 2;
    return static_cast<std::int16_t>(u);
  }
  std::int32_t I32() {
    std::uint32_t u = 0;
    for (int i = 0; i < 4; ++i) u = (u << 8) | bytes_[pos_ + i];
    pos_ += 4;
    return static_cast<std::int32_t>(u);
  }
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return bytes_.size() - pos_; }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_;
};

/// The firmware's buffer_get_float16/32: the integer as a float divided by a float scale.
inline double FirmwareFloat(std::int32_t raw, float scale) {
  return static_cast<double>(static_cast<float>(raw) / scale);
}

/// Throws VescProtocolError unless `payload` holds at least `needed` bytes.
inline void RequireSize(std::span<const std::uint8_t> payload, std::size_t needed,
                        const char* what) {
  if (payload.size() < needed) {
    throw VescProtocolError(std::string(what) + " payload of " + std::to_string(payload.size()) +
                            " bytes: needs " + std::to_string(needed));
  }
}

}  // namespace ddp::bridge::internal
