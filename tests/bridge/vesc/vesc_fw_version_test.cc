#include "bridge/vesc/vesc_fw_version.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "bridge/vesc/vesc_errors.h"
#include "tests/bridge/vesc/vesc_test_util.h"

namespace ddp::bridge {
namespace {

using testing::Hex;

TEST(VescFwVersionTest, ReplyLayoutOfCommandsC) {
  VescFwVersion v;
  v.major = 5;
  v.minor = 2;
  v.hardware_name = "410";
  for (int i = 0; i < 12; ++i) v.uuid[i] = static_cast<std::uint8_t>(0xA0 + i);
  v.pairing_done = true;
  v.test_version = 0;
  v.hardware_type = 0;
  v.custom_config = true;
  const std::vector<std::uint8_t> p = EncodeFwVersionReply(v);
  EXPECT_EQ(p, Hex("00 05 02 34 31 30 00 a0 a1 a2 a3 a4 a5 a6 a7 a8 a9 aa ab 01 00 00 01"));
  EXPECT_EQ(p.size(), 23u);
  EXPECT_EQ(DecodeFwVersionReply(p), v);
}

TEST(VescFwVersionTest, OlderShorterRepliesKeepWhatTheyHave) {
  const VescFwVersion v = DecodeFwVersionReply(Hex("00 03 28 34 31 30 00"));
  EXPECT_EQ(v.major, 3);
  EXPECT_EQ(v.minor, 40);
  EXPECT_EQ(v.hardware_name, "410");
  EXPECT_FALSE(v.pairing_done);
  const VescFwVersion bare = DecodeFwVersionReply(Hex("00 02 11"));
  EXPECT_EQ(bare.minor, 17);
  EXPECT_EQ(bare.hardware_name, "");
}

TEST(VescFwVersionTest, RejectsWhatIsNoReply) {
  EXPECT_THROW(DecodeFwVersionReply(Hex("00 05")), VescProtocolError);
  EXPECT_THROW(DecodeFwVersionReply(Hex("04 05 02")), VescProtocolError);
  VescFwVersion bad;
  bad.hardware_name = std::string(
      "4\0"
      "10",
      3);
  EXPECT_THROW(EncodeFwVersionReply(bad), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::bridge
