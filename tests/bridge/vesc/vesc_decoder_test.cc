#include "bridge/vesc/vesc_decoder.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "bridge/vesc/vesc_commands.h"
#include "bridge/vesc/vesc_crc.h"
#include "bridge/vesc/vesc_frame.h"
#include "bridge/vesc/vesc_values.h"
#include "tests/bridge/vesc/vesc_test_util.h"

namespace ddp::bridge {
namespace {

using Bytes = std::vector<std::uint8_t>;
using testing::Hex;

// a frame in the long form whatever the size (the encoder never makes a long 255 or less)
Bytes LongFrame(const Bytes& payload) {
  Bytes f;
  f.reserve(payload.size() + kVescLongOverhead);
  f.push_back(0x03);
  f.push_back(static_cast<std::uint8_t>(payload.size() >> 8));
  f.push_back(static_cast<std::uint8_t>(payload.size() & 0xFF));
  for (const std::uint8_t b : payload) f.push_back(b);
  const std::uint16_t crc = Crc16Xmodem(payload);
  f.push_back(static_cast<std::uint8_t>(crc >> 8));
  f.push_back(static_cast<std::uint8_t>(crc & 0xFF));
  f.push_back(0x03);
  return f;
}

Bytes Payload(std::size_t size, std::uint8_t seed) {
  Bytes p(size);
  for (std::size_t i = 0; i < size; ++i) p[i] = static_cast<std::uint8_t>(seed + 31 * i);
  return p;
}

// what a car's link sees and sends: commands and GET_VALUES replies, in random order
std::vector<Bytes> RandomPayloads(std::mt19937& rng, int count) {
  std::vector<Bytes> payloads;
  std::uniform_int_distribution<int> kind(0, 5);
  std::uniform_int_distribution<std::int32_t> erpm(-23250, 23250);
  for (int i = 0; i < count; ++i) {
    switch (kind(rng)) {
      case 0:
        payloads.push_back(EncodeCommandPayload(VescSetRpm{erpm(rng)}));
        break;
      case 1:
        payloads.push_back(EncodeCommandPayload(VescSetServoPos{0.5}));
        break;
      case 2:
        payloads.push_back(EncodeCommandPayload(VescGetValuesRequest{}));
        break;
      case 3: {
        VescValues v;
        v.erpm = erpm(rng);
        v.tachometer = i;
        payloads.push_back(EncodeValuesReply(v, VescValuesLayout::kFw3_60));
        break;
      }
      case 4:
        payloads.push_back(Payload(300 + i % 200, static_cast<std::uint8_t>(i)));
        break;
      default:
        payloads.push_back(EncodeCommandPayload(VescSetCurrentBrake{20.0}));
    }
  }
  return payloads;
}

// enough non-start bytes to refute any pending candidate at the end of a stream
Bytes Flush() { return Bytes(kVescMaxFrame, 0x00); }

std::vector<Bytes> FeedInChunks(VescDecoder& d, const Bytes& stream, std::mt19937& rng,
                                int max_chunk) {
  std::vector<Bytes> out;
  std::uniform_int_distribution<int> chunk(0, max_chunk);
  std::size_t at = 0;
  while (at < stream.size()) {
    const std::size_t n = std::min<std::size_t>(chunk(rng), stream.size() - at);
    for (Bytes& p : d.Feed({stream.data() + at, n}, 0.0)) out.push_back(std::move(p));
    EXPECT_LT(d.buffered(), kVescMaxFrame);
    at += n;
  }
  return out;
}

TEST(VescDecoderTest, DecodesTheProtocolDocumentsFramesInOneStream) {
  const Bytes stream =
      Hex("02 01 04 40 84 03  02 01 00 00 00 03  02 03 0c 01 f4 e9 cb 03 "
          "02 05 08 00 00 13 88 44 8d 03  02 05 08 ff ff ec 78 2c ad 03");
  VescDecoder d;
  const std::vector<Bytes> p = d.Feed(stream, 0.0);
  ASSERT_EQ(p.size(), 5u);
  EXPECT_EQ(p[0], Hex("04"));
  EXPECT_EQ(p[1], Hex("00"));
  EXPECT_EQ(p[2], Hex("0c 01 f4"));
  EXPECT_EQ(p[3], Hex("08 00 00 13 88"));
  EXPECT_EQ(p[4], Hex("08 ff ff ec 78"));
  EXPECT_EQ(d.counters().payloads, 5u);
  EXPECT_EQ(d.buffered(), 0u);
}

TEST(VescDecoderTest, AnyChunkingGivesTheSamePayloads) {
  std::mt19937 rng(20240610);
  const std::vector<Bytes> payloads = RandomPayloads(rng, 400);
  Bytes stream;
  for (const Bytes& p : payloads) AppendVescFrame(p, stream);
  for (const int max_chunk : {1, 2, 7, 64, 1000}) {
    VescDecoder d;
    EXPECT_EQ(FeedInChunks(d, stream, rng, max_chunk), payloads) << "chunks up to " << max_chunk;
    EXPECT_EQ(d.counters().skipped_bytes, 0u);
  }
}

TEST(VescDecoderTest, GarbageBetweenFramesLosesNoGoodFrame) {
  std::mt19937 rng(7);
  const std::vector<Bytes> payloads = RandomPayloads(rng, 300);
  std::uniform_int_distribution<int> garbage_size(0, 40);
  // start bytes are over-represented so garbage often looks like the start of a frame
  std::uniform_int_distribution<int> garbage_byte(0, 255 + 64);
  Bytes stream;
  for (const Bytes& p : payloads) {
    for (int n = garbage_size(rng); n > 0; --n) {
      const int b = garbage_byte(rng);
      stream.push_back(static_cast<std::uint8_t>(b > 255 ? 2 + (b & 1) : b));
    }
    AppendVescFrame(p, stream);
  }
  const Bytes flush = Flush();
  stream.insert(stream.end(), flush.begin(), flush.end());
  VescDecoder d;
  EXPECT_EQ(FeedInChunks(d, stream, rng, 50), payloads);
  const VescDecoderCounters& c = d.counters();
  EXPECT_GT(c.skipped_bytes, 0u);
  EXPECT_GT(c.bad_lengths + c.bad_stop_bytes + c.bad_crcs, 0u);
}

TEST(VescDecoderTest, ACorruptedCrcRejectsOnlyItsFrame) {
  Bytes bad = EncodeCommandFrame(VescSetRpm{5000});
  bad[bad.size() - 2] ^= 0x01;
  Bytes stream = bad;
  const Bytes good = EncodeCommandFrame(VescSetRpm{-5000});
  stream.insert(stream.end(), good.begin(), good.end());
  VescDecoder d;
  const std::vector<Bytes> p = d.Feed(stream, 0.0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], EncodeCommandPayload(VescSetRpm{-5000}));
  EXPECT_EQ(d.counters().bad_crcs, 1u);
}

TEST(VescDecoderTest, ACorruptedLengthDoesNotSwallowTheFramesAfterIt) {
  // FW ≤ 3.40 dropped a bad frame whole, with what its wrong length covered; 3.48+ does not
  for (const std::uint8_t len : {0x06, 0x04, 0x20, 0xFF, 0x00}) {
    Bytes first = EncodeCommandFrame(VescSetRpm{5000});
    first[1] = len;
    Bytes stream = first;
    const Bytes second = EncodeCommandFrame(VescSetServoPos{0.5});
    const Bytes third = EncodeCommandFrame(VescGetValuesRequest{});
    stream.insert(stream.end(), second.begin(), second.end());
    stream.insert(stream.end(), third.begin(), third.end());
    const Bytes flush = Flush();
    stream.insert(stream.end(), flush.begin(), flush.end());
    VescDecoder d;
    const std::vector<Bytes> p = d.Feed(stream, 0.0);
    ASSERT_EQ(p.size(), 2u) << "length " << int(len);
    EXPECT_EQ(p[0], Hex("0c 01 f4"));
    EXPECT_EQ(p[1], Hex("04"));
  }
}

TEST(VescDecoderTest, PayloadSizesAtTheLimits) {
  struct Case {
    Bytes frame;
    bool accepted;
    const char* what;
  };
  const Case cases[] = {
      {EncodeVescFrame(Payload(254, 1)), true, "short 254"},
      {LongFrame(Payload(254, 2)), false, "long 254 (a short frame can carry it)"},
      {EncodeVescFrame(Payload(255, 3)), true, "short 255"},
      {LongFrame(Payload(255, 4)), true, "long 255"},
      {EncodeVescFrame(Payload(512, 5)), true, "long 512"},
      {LongFrame(Payload(513, 6)), false, "long 513 (over the limit)"},
      {Hex("02 00 11 11 03"), false, "short 0"},
  };
  for (const Case& c : cases) {
    VescDecoder d;
    Bytes stream = c.frame;
    const Bytes after = EncodeCommandFrame(VescAlive{});
    stream.insert(stream.end(), after.begin(), after.end());
    const std::vector<Bytes> p = d.Feed(stream, 0.0);
    ASSERT_EQ(p.size(), c.accepted ? 2u : 1u) << c.what;
    if (c.accepted) {
      const std::size_t header = c.frame[0] == 0x02 ? 2 : 3;
      EXPECT_EQ(p[0], Bytes(c.frame.begin() + header, c.frame.end() - 3)) << c.what;
    } else {
      EXPECT_GE(d.counters().bad_lengths, 1u) << c.what;
      // rejected at once for its length: no waiting for the bytes it claims
      VescDecoder fresh;
      const std::size_t header = c.frame[0] == 0x02 ? 2 : 3;
      EXPECT_TRUE(fresh.Feed({c.frame.data(), header}, 0.0).empty());
      EXPECT_LT(fresh.buffered(), header) << c.what;
      EXPECT_EQ(fresh.counters().bad_lengths, 1u) << c.what;
    }
    EXPECT_EQ(p.back(), Hex("1e")) << c.what;
  }
}

TEST(VescDecoderTest, AHalfFrameIsDroppedAfterOneSecondOfSilence) {
  const Bytes frame = EncodeCommandFrame(VescSetRpm{5000});
  const std::span<const std::uint8_t> head(frame.data(), 4);
  const std::span<const std::uint8_t> tail(frame.data() + 4, frame.size() - 4);
  {
    VescDecoder d;
    EXPECT_TRUE(d.Feed(head, 10.0).empty());
    d.Expire(10.999);
    EXPECT_EQ(d.buffered(), 4u);
    EXPECT_EQ(d.Feed(tail, 10.999).size(), 1u);  // in time: completes
  }
  {
    VescDecoder d;
    EXPECT_TRUE(d.Feed(head, 10.0).empty());
    d.Expire(11.0);
    EXPECT_EQ(d.buffered(), 0u);
    EXPECT_EQ(d.counters().timeouts, 1u);
    EXPECT_EQ(d.counters().timed_out_bytes, 4u);
  }
  {
    // the rest after the timeout is garbage, and the next good frame still decodes
    VescDecoder d;
    EXPECT_TRUE(d.Feed(head, 10.0).empty());
    EXPECT_TRUE(d.Feed(tail, 11.5).empty());
    const std::vector<Bytes> p = d.Feed(EncodeCommandFrame(VescAlive{}), 11.5);
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0], Hex("1e"));
    EXPECT_EQ(d.counters().timeouts, 1u);
  }
  {
    // every byte reloads the timer: a slow but steady frame survives
    VescDecoder d;
    std::size_t got = 0;
    for (std::size_t i = 0; i < frame.size(); ++i) got += d.Feed({&frame[i], 1}, 0.9 * i).size();
    EXPECT_EQ(got, 1u);
  }
  {
    // FW 5.03+: no timer
    VescDecoder d(std::numeric_limits<double>::infinity());
    d.Feed(head, 0.0);
    d.Expire(1e9);
    EXPECT_EQ(d.Feed(tail, 1e9).size(), 1u);
  }
  EXPECT_THROW(VescDecoder(0.0), std::invalid_argument);
}

TEST(VescDecoderTest, APayloadCallbackThatThrowsLeavesTheDecoderConsistent) {
  Bytes stream = EncodeCommandFrame(VescAlive{});
  const Bytes second = EncodeCommandFrame(VescGetValuesRequest{});
  stream.insert(stream.end(), second.begin(), second.end());
  VescDecoder d;
  EXPECT_THROW(d.Feed(stream, 0.0, [](std::span<const std::uint8_t>) { throw 1; }), int);
  // the first frame was consumed when it was handed out; the second is still there
  const std::vector<Bytes> p = d.Feed({}, 0.0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0], Hex("04"));
}

}  // namespace
}  // namespace ddp::bridge
