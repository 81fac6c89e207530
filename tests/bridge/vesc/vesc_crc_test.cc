#include "bridge/vesc/vesc_crc.h"

#include <gtest/gtest.h>

#include <string_view>

namespace ddp::bridge {
namespace {

TEST(VescCrcTest, CheckValueOfTheXmodemCatalogue) {
  constexpr std::string_view kCheck = "123456789";
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(kCheck.data()),
                                            kCheck.size());
  EXPECT_EQ(Crc16Xmodem(bytes), 0x31C3);
}

TEST(VescCrcTest, CrcOfTheProtocolDocumentsPayloads) {
  const std::uint8_t get_values[] = {0x04};
  const std::uint8_t fw_version[] = {0x00};
  const std::uint8_t servo_half[] = {0x0c, 0x01, 0xf4};
  EXPECT_EQ(Crc16Xmodem(get_values), 0x4084);
  EXPECT_EQ(Crc16Xmodem(fw_version), 0x0000);
  EXPECT_EQ(Crc16Xmodem(servo_half), 0xe9cb);
  EXPECT_EQ(Crc16Xmodem({}), 0x0000);
}

}  // namespace
}  // namespace ddp::bridge
