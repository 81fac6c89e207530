#include "bridge/vesc/vesc_commands.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "bridge/vesc/vesc_errors.h"
#include "tests/bridge/vesc/vesc_test_util.h"

namespace ddp::bridge {
namespace {

using testing::Hex;

// vesc-protocol.md, "Frames to test a codec against", byte for byte
TEST(VescCommandsTest, TheProtocolDocumentsTestFrames) {
  EXPECT_EQ(EncodeCommandFrame(VescGetValuesRequest{}), Hex("02 01 04 40 84 03"));
  EXPECT_EQ(EncodeCommandFrame(VescFwVersionRequest{}), Hex("02 01 00 00 00 03"));
  EXPECT_EQ(EncodeCommandFrame(VescSetServoPos{0.5}), Hex("02 03 0c 01 f4 e9 cb 03"));
  EXPECT_EQ(EncodeCommandFrame(VescSetRpm{5000}), Hex("02 05 08 00 00 13 88 44 8d 03"));
  EXPECT_EQ(EncodeCommandFrame(VescSetRpm{-5000}), Hex("02 05 08 ff ff ec 78 2c ad 03"));
  EXPECT_EQ(EncodeCommandFrame(VescSetCurrent{10.0}), Hex("02 05 06 00 00 27 10 40 c5 03"));
  EXPECT_EQ(EncodeCommandFrame(VescSetCurrentBrake{20.0}), Hex("02 05 07 00 00 4e 20 6d 75 03"));
  EXPECT_EQ(EncodeCommandFrame(VescSetDuty{0.1}), Hex("02 05 05 00 00 27 10 ae 17 03"));
}

TEST(VescCommandsTest, AliveIsItsIdAlone) {
  EXPECT_EQ(EncodeCommandPayload(VescAlive{}), Hex("1e"));
}

TEST(VescCommandsTest, EveryCommandRoundTrips) {
  const VescCommand commands[] = {
      VescFwVersionRequest{},
      VescGetValuesRequest{},
      VescSetDuty{-0.25},
      VescSetCurrent{12.5},
      VescSetCurrentBrake{3.0},
      VescSetRpm{-23250},
      VescSetServoPos{0.75},
      VescAlive{},
      VescSetRpm{std::numeric_limits<std::int32_t>::min()},
  };
  for (const VescCommand& c : commands) {
    const std::optional<VescCommand> back = DecodeCommand(EncodeCommandPayload(c));
    ASSERT_TRUE(back.has_value());
    EXPECT_EQ(back->index(), c.index());
    EXPECT_EQ(*back, c);
  }
}

TEST(VescCommandsTest, ValuesComeBackWithinTheirScale) {
  for (double v = -1.0; v <= 1.0; v += 0.0137) {
    const auto duty = DecodeCommand(EncodeCommandPayload(VescSetDuty{v}));
    EXPECT_NEAR(std::get<VescSetDuty>(*duty).duty, v, 1e-5 + 1e-7);
    const auto servo = DecodeCommand(EncodeCommandPayload(VescSetServoPos{(v + 1.0) / 2.0}));
    EXPECT_NEAR(std::get<VescSetServoPos>(*servo).position, (v + 1.0) / 2.0, 1e-3 + 1e-7);
  }
}

TEST(VescCommandsTest, ValuesAreTruncatedTowardZeroAsTheFirmwareReadsThem) {
  // 0.12345678 A × 1000 = 123.45678 → 123 → 0.123 (as a float, then widened)
  const auto back = DecodeCommand(EncodeCommandPayload(VescSetCurrent{0.12345678}));
  EXPECT_EQ(std::get<VescSetCurrent>(*back).amps, static_cast<double>(123.0f / 1000.0f));
  // −1.9 mA → −1 (toward zero, not −2)
  const auto neg = DecodeCommand(EncodeCommandPayload(VescSetCurrent{-0.0019}));
  EXPECT_EQ(std::get<VescSetCurrent>(*neg).amps, static_cast<double>(-1.0f / 1000.0f));
  EXPECT_EQ(EncodeCommandPayload(VescSetServoPos{0.4999}), Hex("0c 01 f3"));
}

TEST(VescCommandsTest, RejectsValuesThatDoNotFitTheirField) {
  EXPECT_THROW(EncodeCommandPayload(VescSetServoPos{40.0}), std::invalid_argument);
  EXPECT_THROW(EncodeCommandPayload(VescSetCurrent{std::nan("")}), std::invalid_argument);
  EXPECT_THROW(EncodeCommandPayload(VescSetDuty{1e6}), std::invalid_argument);
  std::vector<std::uint8_t> out = {0x55};
  EXPECT_THROW(AppendCommandFrame(VescSetCurrentBrake{1e9}, out), std::invalid_argument);
  EXPECT_EQ(out, Hex("55"));  // nothing half-written
}

TEST(VescCommandsTest, DecodeRejectsShortPayloadsAndIgnoresUnknownIds) {
  EXPECT_THROW(DecodeCommand({}), VescProtocolError);
  EXPECT_THROW(DecodeCommand(Hex("08 00 00 13")), VescProtocolError);
  EXPECT_THROW(DecodeCommand(Hex("0c 01")), VescProtocolError);
  EXPECT_FALSE(DecodeCommand(Hex("09 00 00 00 00")).has_value());  // SET_POS: not spoken here
  EXPECT_FALSE(DecodeCommand(Hex("32 00 00 00 01")).has_value());  // GET_VALUES_SELECTIVE
  // the firmware ignores bytes after the fields
  EXPECT_EQ(DecodeCommand(Hex("08 00 00 13 88 ff")), VescCommand{VescSetRpm{5000}});
}

TEST(VescCommandsTest, NamesOfIds) {
  EXPECT_EQ(VescCommandName(8), "SET_RPM");
  EXPECT_EQ(VescCommandName(12), "SET_SERVO_POS");
  EXPECT_EQ(VescCommandName(99), "unknown");
}

}  // namespace
}  // namespace ddp::bridge
