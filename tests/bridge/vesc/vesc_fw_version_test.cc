#include "bridge/vesc/vesc_fw_version.h"

#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "bridge/vesc/vesc_errors.h"
#include "bridge/vesc/vesc_frame.h"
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
  v.custom_config = 1;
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

VescFwVersion DocumentsContents(VescRelease release) {
  VescFwVersion v = FwVersionOfRelease(release);
  for (int i = 0; i < 12; ++i) v.uuid[i] = static_cast<std::uint8_t>(i);
  return v;
}

// vesc-protocol.md's test frames, both ways
TEST(VescFwVersionTest, TheDocumentsFrames503And605) {
  for (const auto& [release, frame_hex, size] :
       {std::tuple{VescRelease{6, 5}, testing::kFwVersion605Frame, 32u},
        std::tuple{VescRelease{5, 3}, testing::kFwVersion503Frame, 26u}}) {
    const std::vector<std::uint8_t> frame = Hex(frame_hex);
    const std::vector<std::uint8_t> payload = testing::ShortFramePayload(frame);
    ASSERT_EQ(payload.size(), size) << release.ToString();
    const VescFwVersion v = DecodeFwVersionReply(payload);
    EXPECT_EQ(v, DocumentsContents(release)) << release.ToString();
    EXPECT_EQ(v.release(), release);
    EXPECT_EQ(EncodeVescFrame(EncodeFwVersionReply(v)), frame) << release.ToString();
  }
}

TEST(VescFwVersionTest, EachReleaseAppendsItsFields) {
  EXPECT_EQ(EncodeFwVersionReply(FwVersionOfRelease({5, 2})).size(), 23u);
  EXPECT_EQ(EncodeFwVersionReply(FwVersionOfRelease({5, 3})).size(), 26u);
  EXPECT_EQ(EncodeFwVersionReply(FwVersionOfRelease({6, 0})).size(), 28u);
  EXPECT_EQ(EncodeFwVersionReply(FwVersionOfRelease({6, 2})).size(), 28u);
  EXPECT_EQ(EncodeFwVersionReply(FwVersionOfRelease({6, 5})).size(), 32u);
  EXPECT_EQ(EncodeFwVersionReply(FwVersionOfRelease({7, 0})).size(), 32u);
  // 6.00's firmware name and CRC, with values
  VescFwVersion v = FwVersionOfRelease({6, 6});
  v.firmware_name = "custom";
  v.hardware_config_crc = 0xDEADBEEF;
  v.custom_config = 2;  // a count from 6.00
  EXPECT_EQ(DecodeFwVersionReply(EncodeFwVersionReply(v)), v);
}

TEST(VescFwVersionTest, ABetasPartialFieldsAreReadAsFarAsTheyGo) {
  VescFwVersion beta = FwVersionOfRelease({6, 5});
  beta.test_version = 12;
  beta.firmware_name = "beta";
  const std::vector<std::uint8_t> whole = EncodeFwVersionReply(beta);
  // every cut of the reply after major and minor reads, keeping what is whole
  for (std::size_t n = 3; n < whole.size(); ++n) {
    const std::vector<std::uint8_t> cut(whole.begin(), whole.begin() + n);
    const VescFwVersion v = DecodeFwVersionReply(cut);
    EXPECT_EQ(v.release(), (VescRelease{6, 5})) << n;
    EXPECT_FALSE(v.hardware_config_crc.has_value()) << n;  // its 4 bytes never all there
  }
  const VescFwVersion flags_only = DecodeFwVersionReply(std::vector<std::uint8_t>(
      whole.begin(), whole.begin() + 24));  // 5.02's 23, then one of 5.03's three flags
  EXPECT_EQ(flags_only.test_version, 12);
  EXPECT_EQ(flags_only.phase_filters, std::optional<std::uint8_t>(0));
  EXPECT_FALSE(flags_only.hardware_qml.has_value());
  EXPECT_FALSE(flags_only.firmware_name.has_value());
  // a firmware name cut before its terminator: the name kept, nothing after
  const VescFwVersion cut_name = DecodeFwVersionReply(std::vector<std::uint8_t>(
      whole.begin(), whole.begin() + 29));  // 27 bytes up to the NRF flags, then "be"
  EXPECT_EQ(cut_name.firmware_name, std::optional<std::string>("be"));
  EXPECT_FALSE(cut_name.hardware_config_crc.has_value());
}

TEST(VescFwVersionTest, RepliesLongerThanKnownAreRead) {
  std::vector<std::uint8_t> p = EncodeFwVersionReply(DocumentsContents({6, 5}));
  p.insert(p.end(), {0x01, 0x02, 0x03, 0x00, 0x09});  // a later release's fields
  EXPECT_EQ(DecodeFwVersionReply(p), DocumentsContents({6, 5}));
}

TEST(VescFwVersionTest, OptionalFieldsGoOutInOrderOnly) {
  VescFwVersion v = FwVersionOfRelease({5, 2});
  v.hardware_config_crc = 1;  // without the fields before it
  EXPECT_THROW(EncodeFwVersionReply(v), std::invalid_argument);
  VescFwVersion name = FwVersionOfRelease({6, 0});
  name.firmware_name = std::string("a\0b", 3);
  EXPECT_THROW(EncodeFwVersionReply(name), std::invalid_argument);
}

TEST(VescFwVersionTest, ReleasesReadAsVescToolWritesThem) {
  EXPECT_EQ(VescRelease::Parse("6.05"), (VescRelease{6, 5}));
  EXPECT_EQ(VescRelease::Parse("5.02"), (VescRelease{5, 2}));
  EXPECT_EQ(VescRelease::Parse("3.60"), (VescRelease{3, 60}));
  EXPECT_EQ(VescRelease::Parse("12.10"), (VescRelease{12, 10}));
  for (const char* bad : {"", "6", "6.5", "6.005", ".05", "6.0x", "-6.05", "+6.05", "6,05",
                          "256.00", "6.05 ", "a.bc", "1234.00"}) {
    EXPECT_FALSE(VescRelease::Parse(bad).has_value()) << bad;
  }
  EXPECT_EQ((VescRelease{6, 5}).ToString(), "6.05");
  EXPECT_EQ((VescRelease{3, 60}).ToString(), "3.60");
  EXPECT_LT((VescRelease{5, 2}), (VescRelease{5, 3}));
  EXPECT_LT((VescRelease{5, 60}), (VescRelease{6, 0}));
}

}  // namespace
}  // namespace ddp::bridge
