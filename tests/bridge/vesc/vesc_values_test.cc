#include "bridge/vesc/vesc_values.h"

#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

#include "bridge/vesc/vesc_errors.h"
#include "bridge/vesc/vesc_frame.h"
#include "tests/bridge/vesc/vesc_test_util.h"

namespace ddp::bridge {
namespace {

VescValues Sample() {
  VescValues v;
  v.temp_fet = 31.4;
  v.temp_motor = -5.5;
  v.motor_current = 12.34;
  v.input_current = -3.21;
  v.id = 0.5;
  v.iq = 11.25;
  v.duty = -0.456;
  v.erpm = -12345;
  v.input_voltage = 11.1;
  v.amp_hours = 0.1234;
  v.amp_hours_charged = 0.0042;
  v.watt_hours = 1.5;
  v.watt_hours_charged = 0.25;
  v.tachometer = -987654;
  v.tachometer_abs = 1234567;
  v.fault_code = 3;
  v.pid_pos = 123.456789;
  v.controller_id = 7;
  v.temp_mos1 = 30.1;
  v.temp_mos2 = 30.2;
  v.temp_mos3 = 30.3;
  v.vd = -1.25;
  v.vq = 9.875;
  return v;
}

int32_t I32At(const std::vector<std::uint8_t>& p, std::size_t at) {
  return static_cast<int32_t>((static_cast<uint32_t>(p[at]) << 24) | (p[at + 1] << 16) |
                              (p[at + 2] << 8) | p[at + 3]);
}
int16_t I16At(const std::vector<std::uint8_t>& p, std::size_t at) {
  return static_cast<int16_t>((p[at] << 8) | p[at + 1]);
}

TEST(VescValuesTest, FieldsSitAtTheDocumentedOffsets) {
  const std::vector<std::uint8_t> p = EncodeValuesReply(Sample(), VescValuesLayout::kFw3_60);
  ASSERT_EQ(p.size(), kVescValuesFw3_60Size);
  EXPECT_EQ(p[0], 4);
  EXPECT_EQ(I16At(p, 1), 314);
  EXPECT_EQ(I16At(p, 3), -55);
  EXPECT_EQ(I32At(p, 5), 1234);
  EXPECT_EQ(I32At(p, 9), -321);
  EXPECT_EQ(I16At(p, 21), -456);
  EXPECT_EQ(I32At(p, 23), -12345);
  EXPECT_EQ(I16At(p, 27), 111);
  EXPECT_EQ(I32At(p, 45), -987654);
  EXPECT_EQ(I32At(p, 49), 1234567);
  EXPECT_EQ(p[53], 3);
  EXPECT_EQ(I32At(p, 54), 123456789);
  EXPECT_EQ(p[58], 7);
  EXPECT_EQ(I16At(p, 63), 303);
  EXPECT_EQ(I32At(p, 65), -1250);
  EXPECT_EQ(I32At(p, 69), 9875);
}

TEST(VescValuesTest, RoundTripWithinTheScale) {
  const VescValues in = Sample();
  const VescValues out = DecodeValuesReply(EncodeValuesReply(in, VescValuesLayout::kFw3_60));
  EXPECT_EQ(out.erpm, in.erpm);
  EXPECT_EQ(out.tachometer, in.tachometer);
  EXPECT_EQ(out.tachometer_abs, in.tachometer_abs);
  EXPECT_EQ(out.fault_code, in.fault_code);
  EXPECT_EQ(out.controller_id, in.controller_id);
  EXPECT_NEAR(out.input_voltage, in.input_voltage, 0.1);
  EXPECT_NEAR(out.motor_current, in.motor_current, 0.01);
  EXPECT_NEAR(out.duty, in.duty, 0.001);
  EXPECT_NEAR(out.pid_pos, in.pid_pos, 1e-6);
  EXPECT_NEAR(out.vq, in.vq, 1e-3);
  // a value that is exact at its scale comes back exactly
  VescValues exact;
  exact.input_voltage = 12.5;
  exact.motor_current = -7.25;
  EXPECT_EQ(DecodeValuesReply(EncodeValuesReply(exact, VescValuesLayout::kFw3_60)), exact);
}

TEST(VescValuesTest, LayoutByFirmwareVersion) {
  EXPECT_EQ(ValuesLayoutFor(3, 60), VescValuesLayout::kFw3_60);
  EXPECT_EQ(ValuesLayoutFor(4, 1), VescValuesLayout::kFw3_60);
  EXPECT_EQ(ValuesLayoutFor(5, 2), VescValuesLayout::kFw3_60);
  for (const auto& [major, minor] : {std::pair{5, 3}, {6, 0}, {6, 2}, {6, 5}, {6, 6}, {7, 0}}) {
    EXPECT_EQ(ValuesLayoutFor(static_cast<std::uint8_t>(major), static_cast<std::uint8_t>(minor)),
              VescValuesLayout::kFw5_03)
        << major << "." << minor;
  }
  EXPECT_THROW(ValuesLayoutFor(3, 48), VescUnsupportedFirmware);
  EXPECT_THROW(ValuesLayoutFor(7, 1), VescUnsupportedFirmware);
  EXPECT_THROW(ValuesLayoutFor(8, 0), VescUnsupportedFirmware);
  try {
    ValuesLayoutFor(7, 1);
    FAIL();
  } catch (const VescUnsupportedFirmware& e) {
    EXPECT_NE(std::string(e.what()).find("7.01"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("FW 3.60 to 7.00"), std::string::npos) << e.what();
  }
}

// vesc-protocol.md's 74-byte test frame, both ways
TEST(VescValuesTest, TheDocumentsFw503FrameDecodesAndEncodes) {
  const std::vector<std::uint8_t> frame = testing::Hex(testing::kGetValues74Frame);
  const std::vector<std::uint8_t> payload = testing::ShortFramePayload(frame);
  ASSERT_EQ(payload.size(), kVescValuesFw5_03Size);
  const VescValues v = DecodeValuesReply(payload);
  EXPECT_EQ(v.temp_fet, 25.0);
  EXPECT_EQ(v.temp_motor, 30.0);
  EXPECT_EQ(v.motor_current, 1.5);
  EXPECT_EQ(v.input_current, 0.5);
  EXPECT_EQ(v.id, 0.0);
  EXPECT_EQ(v.iq, 1.5);
  EXPECT_EQ(v.duty, 0.1);
  EXPECT_EQ(v.erpm, 5000);
  EXPECT_EQ(v.input_voltage, 16.8);
  EXPECT_EQ(v.amp_hours, 0.01);
  EXPECT_EQ(v.watt_hours, 0.17);
  EXPECT_EQ(v.tachometer, 1234);
  EXPECT_EQ(v.tachometer_abs, 5678);
  EXPECT_EQ(v.fault_code, 0);
  EXPECT_EQ(v.temp_mos1, 25.0);
  EXPECT_EQ(v.temp_mos3, 25.0);
  EXPECT_EQ(v.vd, 0.5);
  EXPECT_EQ(v.vq, 1.2);
  ASSERT_TRUE(v.status.has_value());
  EXPECT_EQ(*v.status, kVescStatusTimeout);
  EXPECT_EQ(EncodeVescFrame(EncodeValuesReply(v, VescValuesLayout::kFw5_03)), frame);
}

TEST(VescValuesTest, TheStatusByteIsWrittenOnlyInThe503Layout) {
  VescValues v = Sample();
  v.status = kVescStatusKillSwitch;
  const std::vector<std::uint8_t> old_layout = EncodeValuesReply(v, VescValuesLayout::kFw3_60);
  EXPECT_EQ(old_layout.size(), kVescValuesFw3_60Size);
  EXPECT_FALSE(DecodeValuesReply(old_layout).status.has_value());  // 5.02, or an early beta
  const std::vector<std::uint8_t> new_layout = EncodeValuesReply(v, VescValuesLayout::kFw5_03);
  ASSERT_EQ(new_layout.size(), kVescValuesFw5_03Size);
  EXPECT_EQ(new_layout.back(), kVescStatusKillSwitch);
  EXPECT_EQ(DecodeValuesReply(new_layout), v);
  v.status.reset();
  EXPECT_EQ(EncodeValuesReply(v, VescValuesLayout::kFw5_03).back(), 0);  // absent: none set
}

TEST(VescValuesTest, UnknownFaultCodesAreReadAndNamed) {
  std::vector<std::uint8_t> p = EncodeValuesReply(Sample(), VescValuesLayout::kFw5_03);
  p[53] = 200;  // no release defines it
  EXPECT_EQ(DecodeValuesReply(p).fault_code, 200);
  EXPECT_EQ(VescFaultText(200), "fault code 200 (not defined up to FW 7.00)");
  EXPECT_EQ(VescFaultText(33), "fault code 33");  // 7.00's last
  EXPECT_EQ(VescFaultText(34), "fault code 34 (not defined up to FW 7.00)");
}

TEST(VescValuesTest, ShortOrForeignRepliesAreErrorsLongerOnesAreRead) {
  std::vector<std::uint8_t> p = EncodeValuesReply(Sample(), VescValuesLayout::kFw3_60);
  p.push_back(0x01);                            // 5.03's status byte
  p.insert(p.end(), {0xde, 0xad, 0xbe, 0xef});  // a later release's fields: ignored
  const VescValues longer = DecodeValuesReply(p);
  EXPECT_EQ(longer.erpm, -12345);
  EXPECT_EQ(longer.status, std::optional<std::uint8_t>(0x01));
  p.resize(72);
  EXPECT_THROW(DecodeValuesReply(p), VescProtocolError);
  p.resize(73);
  p[0] = 0;
  EXPECT_THROW(DecodeValuesReply(p), VescProtocolError);
}

TEST(VescValuesTest, EncodeRejectsValuesThatDoNotFit) {
  VescValues v;
  v.input_voltage = 4000.0;  // × 10 beyond int16
  EXPECT_THROW(EncodeValuesReply(v, VescValuesLayout::kFw3_60), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::bridge
