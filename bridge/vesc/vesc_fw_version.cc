#include "bridge/vesc/vesc_fw_version.h"

#include <algorithm>
#include <charconv>
#include <functional>
#include <iterator>
#include <stdexcept>

#include "bridge/vesc/vesc_bytes_internal.h"
#include "bridge/vesc/vesc_commands.h"
#include "bridge/vesc/vesc_errors.h"

namespace ddp::bridge {
namespace {

void RequireNoZero(const std::string& name, const char* field) {
  if (name.find('\0') != std::string::npos) {
    throw std::invalid_argument(std::string("VESC FW_VERSION ") + field +
                                " must not contain a zero byte");
  }
}

void AppendName(const std::string& name, std::vector<std::uint8_t>& out) {
  out.insert(out.end(), name.begin(), name.end());
  out.push_back(0);
}

// A zero-terminated name from `pos`: false (the name kept, `pos` at the end) if the payload
// ends before its terminator.
bool ReadName(std::span<const std::uint8_t> payload, std::size_t& pos, std::string& name) {
  const auto begin = payload.begin() + static_cast<std::ptrdiff_t>(pos);
  const auto end = std::find(begin, payload.end(), std::uint8_t{0});
  name.assign(begin, end);
  if (end == payload.end()) {
    pos = payload.size();
    return false;
  }
  pos = static_cast<std::size_t>(end - payload.begin()) + 1;
  return true;
}

// The next byte into `field` if one remains.
bool ReadByte(std::span<const std::uint8_t> payload, std::size_t& pos,
              std::optional<std::uint8_t>& field) {
  if (pos >= payload.size()) return false;
  field = payload[pos++];
  return true;
}

}  // namespace

std::string VescRelease::ToString() const {
  return std::to_string(major) + "." + (minor < 10 ? "0" : "") + std::to_string(minor);
}

std::optional<VescRelease> VescRelease::Parse(std::string_view text) {
  const std::size_t dot = text.find('.');
  if (dot == std::string_view::npos || dot == 0 || dot > 3 || text.size() != dot + 3) return {};
  const auto number = [](std::string_view digits) -> std::optional<std::uint8_t> {
    unsigned value = 0;
    const char* last = digits.data() + digits.size();
    const auto [ptr, ec] = std::from_chars(digits.data(), last, value);
    // from_chars takes no sign or space, so a whole match is digits only
    if (ec != std::errc() || ptr != last || value > 255) return {};
    return static_cast<std::uint8_t>(value);
  };
  const std::optional<std::uint8_t> major = number(text.substr(0, dot));
  const std::optional<std::uint8_t> minor = number(text.substr(dot + 1));
  if (!major || !minor) return {};
  return VescRelease{*major, *minor};
}

VescFwVersion FwVersionOfRelease(VescRelease release) {
  VescFwVersion v;
  v.major = release.major;
  v.minor = release.minor;
  if (release >= VescRelease{5, 3}) v.phase_filters = v.hardware_qml = v.app_qml = 0;
  if (release >= VescRelease{6, 0}) {
    v.nrf_flags = 0;
    v.firmware_name = "";
  }
  if (release >= VescRelease{6, 5}) v.hardware_config_crc = 0;
  return v;
}

void AppendFwVersionReply(const VescFwVersion& v, std::vector<std::uint8_t>& out) {
  RequireNoZero(v.hardware_name, "hardware_name");
  if (v.firmware_name) RequireNoZero(*v.firmware_name, "firmware_name");
  // in wire order: a present field after an absent one cannot be written
  const bool present[] = {v.phase_filters.has_value(), v.hardware_qml.has_value(),
                          v.app_qml.has_value(),       v.nrf_flags.has_value(),
                          v.firmware_name.has_value(), v.hardware_config_crc.has_value()};
  if (!std::is_sorted(std::begin(present), std::end(present), std::greater<>())) {
    throw std::invalid_argument(
        "VESC FW_VERSION optional fields must be present in order (one after an absent one)");
  }
  out.push_back(static_cast<std::uint8_t>(VescCommandId::kFwVersion));
  out.push_back(v.major);
  out.push_back(v.minor);
  AppendName(v.hardware_name, out);
  out.insert(out.end(), v.uuid.begin(), v.uuid.end());
  out.push_back(v.pairing_done ? 1 : 0);
  out.push_back(v.test_version);
  out.push_back(v.hardware_type);
  out.push_back(v.custom_config);
  for (const std::optional<std::uint8_t>& b :
       {v.phase_filters, v.hardware_qml, v.app_qml, v.nrf_flags}) {
    if (b) out.push_back(*b);
  }
  if (v.firmware_name) AppendName(*v.firmware_name, out);
  if (v.hardware_config_crc) {
    internal::AppendI32(out, static_cast<std::int32_t>(*v.hardware_config_crc));
  }
}

std::vector<std::uint8_t> EncodeFwVersionReply(const VescFwVersion& version) {
  std::vector<std::uint8_t> out;
  AppendFwVersionReply(version, out);
  return out;
}

VescFwVersion DecodeFwVersionReply(std::span<const std::uint8_t> payload) {
  internal::RequireSize(payload, 3, "FW_VERSION reply");
  if (payload[0] != static_cast<std::uint8_t>(VescCommandId::kFwVersion)) {
    throw VescProtocolError("FW_VERSION reply starts with id " + std::to_string(payload[0]));
  }
  VescFwVersion v;
  v.major = payload[1];
  v.minor = payload[2];
  std::size_t pos = 3;
  if (!ReadName(payload, pos, v.hardware_name)) return v;
  if (payload.size() - pos < v.uuid.size()) return v;
  std::copy_n(payload.begin() + static_cast<std::ptrdiff_t>(pos), v.uuid.size(), v.uuid.begin());
  pos += v.uuid.size();
  if (pos < payload.size()) v.pairing_done = payload[pos++] != 0;
  if (pos < payload.size()) v.test_version = payload[pos++];
  if (pos < payload.size()) v.hardware_type = payload[pos++];
  if (pos < payload.size()) v.custom_config = payload[pos++];
  // the fields 5.03 and 6.00 append, each only if it is there
  if (!ReadByte(payload, pos, v.phase_filters) || !ReadByte(payload, pos, v.hardware_qml) ||
      !ReadByte(payload, pos, v.app_qml) || !ReadByte(payload, pos, v.nrf_flags)) {
    return v;
  }
  if (pos >= payload.size()) return v;
  v.firmware_name.emplace();
  if (!ReadName(payload, pos, *v.firmware_name)) return v;
  // 6.05's CRC, read only whole; what follows it is a newer release's
  if (payload.size() - pos >= 4) {
    internal::ByteReader r(payload, pos);
    v.hardware_config_crc = static_cast<std::uint32_t>(r.I32());
  }
  return v;
}

}  // namespace ddp::bridge
