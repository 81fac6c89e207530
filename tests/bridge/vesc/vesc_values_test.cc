#include "bridge/vesc/vesc_values.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "bridge/vesc/vesc_errors.h"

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
  const VescValues out = DecodeValuesReply(EncodeValuesReply(in, VescValuesLayout::kFw3_60),
                                           VescValuesLayout::kFw3_60);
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
  EXPECT_EQ(DecodeValuesReply(EncodeValuesReply(exact, VescValuesLayout::kFw3_60),
                              VescValuesLayout::kFw3_60),
            exact);
}

TEST(VescValuesTest, LayoutByFirmwareVersion) {
  EXPECT_EQ(ValuesLayoutFor(3, 60), VescValuesLayout::kFw3_60);
  EXPECT_EQ(ValuesLayoutFor(4, 1), VescValuesLayout::kFw3_60);
  EXPECT_EQ(ValuesLayoutFor(5, 2), VescValuesLayout::kFw3_60);
  EXPECT_THROW(ValuesLayoutFor(3, 48), VescUnsupportedFirmware);
  EXPECT_THROW(ValuesLayoutFor(5, 3), VescUnsupportedFirmware);
  EXPECT_THROW(ValuesLayoutFor(6, 0), VescUnsupportedFirmware);
  try {
    ValuesLayoutFor(5, 3);
    FAIL();
  } catch (const VescUnsupportedFirmware& e) {
    EXPECT_NE(std::string(e.what()).find("5.03"), std::string::npos) << e.what();
  }
}

TEST(VescValuesTest, ShortOrForeignRepliesAreErrorsLongerOnesAreRead) {
  std::vector<std::uint8_t> p = EncodeValuesReply(Sample(), VescValuesLayout::kFw3_60);
  p.push_back(0x01);  // 5.03's status byte: not ours, ignored
  EXPECT_EQ(DecodeValuesReply(p, VescValuesLayout::kFw3_60).erpm, -12345);
  p.resize(72);
  EXPECT_THROW(DecodeValuesReply(p, VescValuesLayout::kFw3_60), VescProtocolError);
  p.resize(73);
  p[0] = 0;
  EXPECT_THROW(DecodeValuesReply(p, VescValuesLayout::kFw3_60), VescProtocolError);
}

TEST(VescValuesTest, EncodeRejectsValuesThatDoNotFit) {
  VescValues v;
  v.input_voltage = 4000.0;  // × 10 beyond int16
  EXPECT_THROW(EncodeValuesReply(v, VescValuesLayout::kFw3_60), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::bridge
