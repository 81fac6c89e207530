#pragma once

/// @file
/// The streaming VESC frame decoder, with the firmware's own rules (FW 3.48–5.02 packet.c,
/// vesc-protocol.md "How the firmware decodes"): it takes bytes in any chunking, rejects a
/// start byte at once for an impossible length, and after any rejection resumes at the byte
/// after the rejected start byte, so no good frame is lost after or inside garbage.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace ddp::bridge {

/// FW 3.48–5.02 drop a half frame after this long without a new byte (PACKET_RX_TIMEOUT).
inline constexpr double kVescHalfFrameTimeout = 1.0;

/// What the decoder threw away, and why (every rejection counts once).
struct VescDecoderCounters {
  std::uint64_t payloads = 0;         ///< good frames decoded
  std::uint64_t skipped_bytes = 0;    ///< bytes that were no start byte where a frame was sought
  std::uint64_t bad_lengths = 0;      ///< start bytes rejected for the length after them
  std::uint64_t bad_stop_bytes = 0;   ///< whole frames whose stop byte was not 0x03
  std::uint64_t bad_crcs = 0;         ///< whole frames whose CRC did not match
  std::uint64_t timeouts = 0;         ///< half frames dropped by the half-frame timeout
  std::uint64_t timed_out_bytes = 0;  ///< bytes those half frames held
};

/// Decodes VESC frames from a byte stream. Deterministic: time is the caller's.
class VescDecoder final {
 public:
  /// `half_frame_timeout` (s) drops buffered bytes after that long without a new byte; pass
  /// infinity for FW 5.03 and later, which wait for the rest forever.
  explicit VescDecoder(double half_frame_timeout = kVescHalfFrameTimeout);

  /// Takes `bytes` received at time `now` (s, never decreasing) and calls
  /// `on_payload(std::span<const std::uint8_t>)` for every frame they complete, in order. The
  /// span lives until the callback returns. First applies the half-frame timeout at `now`.
  template <typename OnPayload>
  void Feed(std::span<const std::uint8_t> bytes, double now, OnPayload&& on_payload);

  /// Feed, collecting the payloads.
  std::vector<std::vector<std::uint8_t>> Feed(std::span<const std::uint8_t> bytes, double now);

  /// Applies the half-frame timeout at `now` without new bytes.
  void Expire(double now);

  /// Bytes held for a frame not yet complete (always fewer than kVescMaxFrame).
  std::size_t buffered() const { return buffer_.size(); }
  const VescDecoderCounters& counters() const { return counters_; }

 private:
  // one decoding attempt at buffer_[at]
  struct Attempt {
    enum Kind { kNeedMore, kReject, kFrame } kind;
    std::size_t payload_offset = 0;
    std::size_t payload_size = 0;
    std::size_t frame_size = 0;
  };
  Attempt TryDecodeAt(std::size_t at);
  void Accept(std::span<const std::uint8_t> bytes, double now);

  double timeout_;
  double last_byte_time_ = 0.0;
  std::vector<std::uint8_t> buffer_;
  VescDecoderCounters counters_;
};

template <typename OnPayload>
void VescDecoder::Feed(std::span<const std::uint8_t> bytes, double now, OnPayload&& on_payload) {
  Accept(bytes, now);
  std::size_t head = 0;
  // drops what was consumed even if the callback throws, so the buffer stays a frame prefix
  struct Consume {
    std::vector<std::uint8_t>& buffer;
    std::size_t& head;
    ~Consume() { buffer.erase(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(head)); }
  } consume{buffer_, head};
  while (head < buffer_.size()) {
    const Attempt attempt = TryDecodeAt(head);
    if (attempt.kind == Attempt::kNeedMore) break;
    if (attempt.kind == Attempt::kReject) {
      ++head;  // the firmware's resync: the very next byte may start a good frame
      continue;
    }
    const std::span<const std::uint8_t> payload(buffer_.data() + attempt.payload_offset,
                                                attempt.payload_size);
    head += attempt.frame_size;
    on_payload(payload);
  }
}

}  // namespace ddp::bridge
