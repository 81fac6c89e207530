#include "bridge/vesc/vesc_commands.h"

#include <string>
#include <type_traits>

#include "bridge/vesc/vesc_bytes_internal.h"
#include "bridge/vesc/vesc_crc.h"
#include "bridge/vesc/vesc_errors.h"
#include "bridge/vesc/vesc_frame.h"

namespace ddp::bridge {
namespace {

using internal::AppendI16;
using internal::AppendI32;
using internal::AppendU8;
using internal::Scaled;

constexpr double kDutyScale = 100000.0;
constexpr double kCurrentScale = 1000.0;
constexpr double kServoScale = 1000.0;

void AppendId(std::vector<std::uint8_t>& out, VescCommandId id) {
  AppendU8(out, static_cast<std::uint8_t>(id));
}

}  // namespace

std::string_view VescCommandName(std::uint8_t id) {
  switch (static_cast<VescCommandId>(id)) {
    case VescCommandId::kFwVersion:
      return "FW_VERSION";
    case VescCommandId::kGetValues:
      return "GET_VALUES";
    case VescCommandId::kSetDuty:
      return "SET_DUTY";
    case VescCommandId::kSetCurrent:
      return "SET_CURRENT";
    case VescCommandId::kSetCurrentBrake:
      return "SET_CURRENT_BRAKE";
    case VescCommandId::kSetRpm:
      return "SET_RPM";
    case VescCommandId::kSetServoPos:
      return "SET_SERVO_POS";
    case VescCommandId::kAlive:
      return "ALIVE";
  }
  return "unknown";
}

void AppendCommandPayload(const VescCommand& command, std::vector<std::uint8_t>& out) {
  std::visit(
      [&out](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, VescFwVersionRequest>) {
          AppendId(out, VescCommandId::kFwVersion);
        } else if constexpr (std::is_same_v<T, VescGetValuesRequest>) {
          AppendId(out, VescCommandId::kGetValues);
        } else if constexpr (std::is_same_v<T, VescSetDuty>) {
          const auto raw = Scaled<std::int32_t>(c.duty, kDutyScale, "SET_DUTY duty");
          AppendId(out, VescCommandId::kSetDuty);
          AppendI32(out, raw);
        } else if constexpr (std::is_same_v<T, VescSetCurrent>) {
          const auto raw = Scaled<std::int32_t>(c.amps, kCurrentScale, "SET_CURRENT amps");
          AppendId(out, VescCommandId::kSetCurrent);
          AppendI32(out, raw);
        } else if constexpr (std::is_same_v<T, VescSetCurrentBrake>) {
          const auto raw = Scaled<std::int32_t>(c.amps, kCurrentScale, "SET_CURRENT_BRAKE amps");
          AppendId(out, VescCommandId::kSetCurrentBrake);
          AppendI32(out, raw);
        } else if constexpr (std::is_same_v<T, VescSetRpm>) {
          AppendId(out, VescCommandId::kSetRpm);
          AppendI32(out, c.erpm);
        } else if constexpr (std::is_same_v<T, VescSetServoPos>) {
          const auto raw = Scaled<std::int16_t>(c.position, kServoScale, "SET_SERVO_POS position");
          AppendId(out, VescCommandId::kSetServoPos);
          AppendI16(out, raw);
        } else {
          static_assert(std::is_same_v<T, VescAlive>);
          AppendId(out, VescCommandId::kAlive);
        }
      },
      command);
}

void AppendCommandFrame(const VescCommand& command, std::vector<std::uint8_t>& out) {
  // a command payload is at most 5 bytes, so always a short frame: write it in place, no copy
  const std::size_t start = out.size();
  out.push_back(kVescShortStart);
  out.push_back(0);
  try {
    AppendCommandPayload(command, out);
  } catch (...) {
    out.resize(start);
    throw;
  }
  const std::size_t len = out.size() - start - 2;
  out[start + 1] = static_cast<std::uint8_t>(len);
  const std::uint16_t crc = Crc16Xmodem({out.data() + start + 2, len});
  out.push_back(static_cast<std::uint8_t>(crc >> 8));
  out.push_back(static_cast<std::uint8_t>(crc & 0xFFu));
  out.push_back(kVescStop);
}

std::vector<std::uint8_t> EncodeCommandPayload(const VescCommand& command) {
  std::vector<std::uint8_t> out;
  AppendCommandPayload(command, out);
  return out;
}

std::vector<std::uint8_t> EncodeCommandFrame(const VescCommand& command) {
  std::vector<std::uint8_t> out;
  AppendCommandFrame(command, out);
  return out;
}

std::optional<VescCommand> DecodeCommand(std::span<const std::uint8_t> payload) {
  internal::RequireSize(payload, 1, "VESC command");
  const std::uint8_t id = payload[0];
  internal::ByteReader r(payload, 1);
  const auto need = [&payload, id](std::size_t size) {
    const std::string what(VescCommandName(id));
    internal::RequireSize(payload, size, what.c_str());
  };
  switch (static_cast<VescCommandId>(id)) {
    case VescCommandId::kFwVersion:
      return VescFwVersionRequest{};
    case VescCommandId::kGetValues:
      return VescGetValuesRequest{};
    case VescCommandId::kSetDuty:
      need(5);
      return VescSetDuty{internal::FirmwareFloat(r.I32(), static_cast<float>(kDutyScale))};
    case VescCommandId::kSetCurrent:
      need(5);
      return VescSetCurrent{internal::FirmwareFloat(r.I32(), static_cast<float>(kCurrentScale))};
    case VescCommandId::kSetCurrentBrake:
      need(5);
      return VescSetCurrentBrake{
          internal::FirmwareFloat(r.I32(), static_cast<float>(kCurrentScale))};
    case VescCommandId::kSetRpm:
      need(5);
      return VescSetRpm{r.I32()};
    case VescCommandId::kSetServoPos:
      need(3);
      return VescSetServoPos{internal::FirmwareFloat(r.I16(), static_cast<float>(kServoScale))};
    case VescCommandId::kAlive:
      return VescAlive{};
  }
  return std::nullopt;
}

}  // namespace ddp::bridge
