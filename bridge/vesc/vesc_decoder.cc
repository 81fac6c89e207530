#include "bridge/vesc/vesc_decoder.h"

#include <stdexcept>

#include "bridge/vesc/vesc_crc.h"
#include "bridge/vesc/vesc_frame.h"

namespace ddp::bridge {

VescDecoder::VescDecoder(double half_frame_timeout) : timeout_(half_frame_timeout) {
  if (!(half_frame_timeout > 0.0)) {
    throw std::invalid_argument("VESC decoder half_frame_timeout must be positive");
  }
  buffer_.reserve(2 * kVescMaxFrame);
}

std::vector<std::vector<std::uint8_t>> VescDecoder::Feed(std::span<const std::uint8_t> bytes,
                                                         double now) {
  std::vector<std::vector<std::uint8_t>> payloads;
  Feed(bytes, now, [&payloads](std::span<const std::uint8_t> payload) {
    payloads.emplace_back(payload.begin(), payload.end());
  });
  return payloads;
}

void VescDecoder::Expire(double now) {
  // the firmware's timer: rx_timeout is reloaded by every byte and the buffer reset at zero
  if (!buffer_.empty() && now - last_byte_time_ >= timeout_) {
    ++counters_.timeouts;
    counters_.timed_out_bytes += buffer_.size();
    buffer_.clear();
  }
}

void VescDecoder::Accept(std::span<const std::uint8_t> bytes, double now) {
  Expire(now);
  if (bytes.empty()) return;
  last_byte_time_ = now;
  buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

VescDecoder::Attempt VescDecoder::TryDecodeAt(std::size_t at) {
  const std::uint8_t* b = buffer_.data() + at;
  const std::size_t available = buffer_.size() - at;
  std::size_t header = 0;
  std::size_t len = 0;
  if (b[0] == kVescShortStart) {
    if (available < 2) return {Attempt::kNeedMore};
    header = 2;
    len = b[1];
    if (len == 0) {
      ++counters_.bad_lengths;
      return {Attempt::kReject};
    }
  } else if (b[0] == kVescLongStart) {
    if (available < 3) return {Attempt::kNeedMore};
    header = 3;
    len = (static_cast<std::size_t>(b[1]) << 8) | b[2];
    // FW 3.48+: a long frame is only for what a short one cannot carry
    if (len < kVescMinLongPayload || len > kVescMaxPayload) {
      ++counters_.bad_lengths;
      return {Attempt::kReject};
    }
  } else {
    ++counters_.skipped_bytes;
    return {Attempt::kReject};
  }
  const std::size_t frame_size = header + len + 3;
  if (available < frame_size) return {Attempt::kNeedMore};
  // the firmware's order: stop byte first, then the CRC
  if (b[frame_size - 1] != kVescStop) {
    ++counters_.bad_stop_bytes;
    return {Attempt::kReject};
  }
  const std::uint16_t crc = static_cast<std::uint16_t>(
      (static_cast<unsigned>(b[header + len]) << 8) | b[header + len + 1]);
  if (Crc16Xmodem({b + header, len}) != crc) {
    ++counters_.bad_crcs;
    return {Attempt::kReject};
  }
  ++counters_.payloads;
  return {Attempt::kFrame, at + header, len, frame_size};
}

}  // namespace ddp::bridge
