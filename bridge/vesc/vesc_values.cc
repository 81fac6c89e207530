#include "bridge/vesc/vesc_values.h"

#include <string>

#include "bridge/vesc/vesc_bytes_internal.h"
#include "bridge/vesc/vesc_commands.h"
#include "bridge/vesc/vesc_errors.h"
#include "bridge/vesc/vesc_fw_version.h"

namespace ddp::bridge {
namespace {

using internal::AppendI16;
using internal::AppendI32;
using internal::Scaled;

constexpr int Version(int major, int minor) { return major * 1000 + minor; }

}  // namespace

VescValuesLayout ValuesLayoutFor(std::uint8_t major, std::uint8_t minor) {
  const int v = Version(major, minor);
  if (v >= Version(3, 60) && v <= Version(5, 2)) return VescValuesLayout::kFw3_60;
  if (v >= Version(5, 3) && v <= Version(7, 0)) return VescValuesLayout::kFw5_03;
  throw VescUnsupportedFirmware("VESC firmware " + VescRelease{major, minor}.ToString() +
                                ": its GET_VALUES layout is not supported (" +
                                kVescSupportedReleases + " are)");
}

std::string VescFaultText(std::uint8_t code) {
  std::string text = "fault code " + std::to_string(code);
  if (code > kVescKnownFaultCodes) text += " (not defined up to FW 7.00)";
  return text;
}

void AppendValuesReply(const VescValues& v, VescValuesLayout layout,
                       std::vector<std::uint8_t>& out) {
  // scale every field before writing any, so a bad value leaves `out` untouched
  const auto temp_fet = Scaled<std::int16_t>(v.temp_fet, 10.0, "GET_VALUES temp_fet");
  const auto temp_motor = Scaled<std::int16_t>(v.temp_motor, 10.0, "GET_VALUES temp_motor");
  const auto motor_current =
      Scaled<std::int32_t>(v.motor_current, 100.0, "GET_VALUES motor_current");
  const auto input_current =
      Scaled<std::int32_t>(v.input_current, 100.0, "GET_VALUES input_current");
  const auto id = Scaled<std::int32_t>(v.id, 100.0, "GET_VALUES id");
  const auto iq = Scaled<std::int32_t>(v.iq, 100.0, "GET_VALUES iq");
  const auto duty = Scaled<std::int16_t>(v.duty, 1000.0, "GET_VALUES duty");
  const auto voltage = Scaled<std::int16_t>(v.input_voltage, 10.0, "GET_VALUES input_voltage");
  const auto ah = Scaled<std::int32_t>(v.amp_hours, 1e4, "GET_VALUES amp_hours");
  const auto ah_c = Scaled<std::int32_t>(v.amp_hours_charged, 1e4, "GET_VALUES amp_hours_charged");
  const auto wh = Scaled<std::int32_t>(v.watt_hours, 1e4, "GET_VALUES watt_hours");
  const auto wh_c =
      Scaled<std::int32_t>(v.watt_hours_charged, 1e4, "GET_VALUES watt_hours_charged");
  const auto pid_pos = Scaled<std::int32_t>(v.pid_pos, 1e6, "GET_VALUES pid_pos");
  const auto mos1 = Scaled<std::int16_t>(v.temp_mos1, 10.0, "GET_VALUES temp_mos1");
  const auto mos2 = Scaled<std::int16_t>(v.temp_mos2, 10.0, "GET_VALUES temp_mos2");
  const auto mos3 = Scaled<std::int16_t>(v.temp_mos3, 10.0, "GET_VALUES temp_mos3");
  const auto vd = Scaled<std::int32_t>(v.vd, 1000.0, "GET_VALUES vd");
  const auto vq = Scaled<std::int32_t>(v.vq, 1000.0, "GET_VALUES vq");

  out.push_back(static_cast<std::uint8_t>(VescCommandId::kGetValues));
  AppendI16(out, temp_fet);          // 1
  AppendI16(out, temp_motor);        // 3
  AppendI32(out, motor_current);     // 5
  AppendI32(out, input_current);     // 9
  AppendI32(out, id);                // 13
  AppendI32(out, iq);                // 17
  AppendI16(out, duty);              // 21
  AppendI32(out, v.erpm);            // 23
  AppendI16(out, voltage);           // 27
  AppendI32(out, ah);                // 29
  AppendI32(out, ah_c);              // 33
  AppendI32(out, wh);                // 37
  AppendI32(out, wh_c);              // 41
  AppendI32(out, v.tachometer);      // 45
  AppendI32(out, v.tachometer_abs);  // 49
  out.push_back(v.fault_code);       // 53
  AppendI32(out, pid_pos);           // 54
  out.push_back(v.controller_id);    // 58
  AppendI16(out, mos1);              // 59
  AppendI16(out, mos2);              // 61
  AppendI16(out, mos3);              // 63
  AppendI32(out, vd);                // 65
  AppendI32(out, vq);                // 69
  if (layout == VescValuesLayout::kFw5_03) out.push_back(v.status.value_or(0));  // 73
}

std::vector<std::uint8_t> EncodeValuesReply(const VescValues& values, VescValuesLayout layout) {
  std::vector<std::uint8_t> out;
  out.reserve(kVescValuesFw5_03Size);
  AppendValuesReply(values, layout, out);
  return out;
}

VescValues DecodeValuesReply(std::span<const std::uint8_t> payload) {
  internal::RequireSize(payload, kVescValuesFw3_60Size, "GET_VALUES reply (FW 3.60-7.00 layout)");
  if (payload[0] != static_cast<std::uint8_t>(VescCommandId::kGetValues)) {
    throw VescProtocolError("GET_VALUES reply starts with id " + std::to_string(payload[0]));
  }
  // the receiving side of the firmware's scaling: the integer over the scale, in double as
  // the public drivers read it
  internal::ByteReader r(payload, 1);
  VescValues v;
  v.temp_fet = r.I16() / 10.0;
  v.temp_motor = r.I16() / 10.0;
  v.motor_current = r.I32() / 100.0;
  v.input_current = r.I32() / 100.0;
  v.id = r.I32() / 100.0;
  v.iq = r.I32() / 100.0;
  v.duty = r.I16() / 1000.0;
  v.erpm = r.I32();
  v.input_voltage = r.I16() / 10.0;
  v.amp_hours = r.I32() / 1e4;
  v.amp_hours_charged = r.I32() / 1e4;
  v.watt_hours = r.I32() / 1e4;
  v.watt_hours_charged = r.I32() / 1e4;
  v.tachometer = r.I32();
  v.tachometer_abs = r.I32();
  v.fault_code = r.U8();
  v.pid_pos = r.I32() / 1e6;
  v.controller_id = r.U8();
  v.temp_mos1 = r.I16() / 10.0;
  v.temp_mos2 = r.I16() / 10.0;
  v.temp_mos3 = r.I16() / 10.0;
  v.vd = r.I32() / 1000.0;
  v.vq = r.I32() / 1000.0;
  if (r.remaining() > 0) v.status = r.U8();  // 5.03+; anything after it is a later release's
  return v;
}

}  // namespace ddp::bridge
