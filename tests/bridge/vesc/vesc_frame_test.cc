#include "bridge/vesc/vesc_frame.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "bridge/vesc/vesc_crc.h"

namespace ddp::bridge {
namespace {

std::vector<std::uint8_t> Payload(std::size_t size) {
  std::vector<std::uint8_t> p(size);
  for (std::size_t i = 0; i < size; ++i) p[i] = static_cast<std::uint8_t>(i * 7 + 1);
  return p;
}

TEST(VescFrameTest, ShortFrameUpTo255Bytes) {
  for (const std::size_t size : {1u, 254u, 255u}) {
    const std::vector<std::uint8_t> p = Payload(size);
    const std::vector<std::uint8_t> f = EncodeVescFrame(p);
    ASSERT_EQ(f.size(), size + kVescShortOverhead);
    EXPECT_EQ(f[0], 0x02);
    EXPECT_EQ(f[1], size);
    EXPECT_TRUE(std::equal(p.begin(), p.end(), f.begin() + 2));
    const std::uint16_t crc = Crc16Xmodem(p);
    EXPECT_EQ(f[2 + size], crc >> 8);
    EXPECT_EQ(f[3 + size], crc & 0xFF);
    EXPECT_EQ(f.back(), 0x03);
  }
}

TEST(VescFrameTest, LongFrameFrom256To512Bytes) {
  for (const std::size_t size : {256u, 512u}) {
    const std::vector<std::uint8_t> p = Payload(size);
    const std::vector<std::uint8_t> f = EncodeVescFrame(p);
    ASSERT_EQ(f.size(), size + kVescLongOverhead);
    EXPECT_EQ(f[0], 0x03);
    EXPECT_EQ(f[1], size >> 8);
    EXPECT_EQ(f[2], size & 0xFF);
    EXPECT_TRUE(std::equal(p.begin(), p.end(), f.begin() + 3));
    EXPECT_EQ(f.back(), 0x03);
  }
}

TEST(VescFrameTest, RejectsEmptyAndOversizedPayloads) {
  EXPECT_THROW(EncodeVescFrame({}), std::invalid_argument);
  EXPECT_THROW(EncodeVescFrame(Payload(513)), std::invalid_argument);
}

TEST(VescFrameTest, AppendKeepsWhatWasThere) {
  std::vector<std::uint8_t> out = {0xAA};
  const std::uint8_t p[] = {0x04};
  AppendVescFrame(p, out);
  EXPECT_EQ(out, (std::vector<std::uint8_t>{0xAA, 0x02, 0x01, 0x04, 0x40, 0x84, 0x03}));
}

}  // namespace
}  // namespace ddp::bridge
