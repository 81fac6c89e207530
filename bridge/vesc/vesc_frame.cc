#include "bridge/vesc/vesc_frame.h"

#include <stdexcept>
#include <string>

#include "bridge/vesc/vesc_crc.h"

namespace ddp::bridge {

void AppendVescFrame(std::span<const std::uint8_t> payload, std::vector<std::uint8_t>& out) {
  const std::size_t len = payload.size();
  if (len == 0 || len > kVescMaxPayload) {
    throw std::invalid_argument("VESC payload of " + std::to_string(len) + " bytes: must be 1 to " +
                                std::to_string(kVescMaxPayload));
  }
  if (len <= kVescMaxShortPayload) {
    out.push_back(kVescShortStart);
    out.push_back(static_cast<std::uint8_t>(len));
  } else {
    out.push_back(kVescLongStart);
    out.push_back(static_cast<std::uint8_t>(len >> 8));
    out.push_back(static_cast<std::uint8_t>(len & 0xFFu));
  }
  out.insert(out.end(), payload.begin(), payload.end());
  const std::uint16_t crc = Crc16Xmodem(payload);
  out.push_back(static_cast<std::uint8_t>(crc >> 8));
  out.push_back(static_cast<std::uint8_t>(crc & 0xFFu));
  out.push_back(kVescStop);
}

std::vector<std::uint8_t> EncodeVescFrame(std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> out;
  out.reserve(payload.size() + kVescLongOverhead);
  AppendVescFrame(payload, out);
  return out;
}

}  // namespace ddp::bridge
