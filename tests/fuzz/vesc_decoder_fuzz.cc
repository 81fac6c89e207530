// libFuzzer target for the VESC stream decoder (and the message decoders behind it).
//
// Input: byte 0 seeds how the rest is chunked and how time advances between chunks; the rest
// is the byte stream. Oracles beyond "no crash, no sanitizer report":
//  - chunking invariance: fed whole or in chunks (at one time), the same payloads come out;
//  - every payload is 1..512 bytes and re-encodes to a frame that decodes to itself;
//  - the decoder never holds a whole frame's worth of bytes;
//  - the message decoders either read a payload or throw VescProtocolError.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "bridge/vesc/vesc_commands.h"
#include "bridge/vesc/vesc_decoder.h"
#include "bridge/vesc/vesc_errors.h"
#include "bridge/vesc/vesc_frame.h"
#include "bridge/vesc/vesc_fw_version.h"
#include "bridge/vesc/vesc_values.h"

namespace {

using ddp::bridge::VescDecoder;
using Payloads = std::vector<std::vector<std::uint8_t>>;

void Check(bool ok) {
  if (!ok) __builtin_trap();
}

void ReadMessages(std::span<const std::uint8_t> payload) {
  using namespace ddp::bridge;
  try {
    (void)DecodeCommand(payload);
  } catch (const VescProtocolError&) {
  }
  try {
    (void)DecodeFwVersionReply(payload);
  } catch (const VescProtocolError&) {
  }
  try {
    (void)DecodeValuesReply(payload);
  } catch (const VescProtocolError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::uint32_t rng = data[0] * 2654435761u + 1;
  const std::span<const std::uint8_t> stream(data + 1, size - 1);

  VescDecoder whole;
  const Payloads all = whole.Feed(stream, 0.0);
  Check(whole.buffered() < ddp::bridge::kVescMaxFrame);

  VescDecoder chunked;
  VescDecoder timed;
  Payloads parts;
  double now = 0.0;
  for (std::size_t at = 0; at < stream.size();) {
    rng = rng * 1103515245u + 12345u;
    const std::size_t n = std::min<std::size_t>(1 + (rng >> 16) % 64, stream.size() - at);
    const std::span<const std::uint8_t> chunk = stream.subspan(at, n);
    for (auto& p : chunked.Feed(chunk, 0.0)) parts.push_back(std::move(p));
    Check(chunked.buffered() < ddp::bridge::kVescMaxFrame);
    // the same bytes with gaps of 0, 0.6 or 1.2 s: exercises the half-frame timeout
    now += 0.6 * ((rng >> 8) % 3);
    timed.Feed(chunk, now, [](std::span<const std::uint8_t> p) {
      Check(!p.empty() && p.size() <= ddp::bridge::kVescMaxPayload);
    });
    Check(timed.buffered() < ddp::bridge::kVescMaxFrame);
    at += n;
  }
  Check(parts == all);
  Check(chunked.counters().payloads == all.size());

  for (const auto& p : all) {
    Check(!p.empty() && p.size() <= ddp::bridge::kVescMaxPayload);
    VescDecoder again;
    const Payloads back = again.Feed(ddp::bridge::EncodeVescFrame(p), 0.0);
    Check(back.size() == 1 && back[0] == p);
    ReadMessages(p);
  }
  return 0;
}
