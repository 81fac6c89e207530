#include "bridge/vesc/vesc_fw_version.h"

#include <algorithm>
#include <stdexcept>

#include "bridge/vesc/vesc_bytes_internal.h"
#include "bridge/vesc/vesc_commands.h"
#include "bridge/vesc/vesc_errors.h"

namespace ddp::bridge {

void AppendFwVersionReply(const VescFwVersion& v, std::vector<std::uint8_t>& out) {
  if (v.hardware_name.find('\0') != std::string::npos) {
    throw std::invalid_argument("VESC FW_VERSION hardware_name must not contain a zero byte");
  }
  out.push_back(static_cast<std::uint8_t>(VescCommandId::kFwVersion));
  out.push_back(v.major);
  out.push_back(v.minor);
  out.insert(out.end(), v.hardware_name.begin(), v.hardware_name.end());
  out.push_back(0);
  out.insert(out.end(), v.uuid.begin(), v.uuid.end());
  out.push_back(v.pairing_done ? 1 : 0);
  out.push_back(v.test_version);
  out.push_back(v.hardware_type);
  out.push_back(v.custom_config ? 1 : 0);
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
  v.hardware_name.clear();
  std::size_t pos = 3;
  const auto end = std::find(payload.begin() + 3, payload.end(), std::uint8_t{0});
  v.hardware_name.assign(payload.begin() + 3, end);
  if (end == payload.end()) return v;
  pos = static_cast<std::size_t>(end - payload.begin()) + 1;
  if (payload.size() - pos < v.uuid.size()) return v;
  std::copy_n(payload.begin() + static_cast<std::ptrdiff_t>(pos), v.uuid.size(), v.uuid.begin());
  pos += v.uuid.size();
  if (pos < payload.size()) v.pairing_done = payload[pos++] != 0;
  if (pos < payload.size()) v.test_version = payload[pos++];
  if (pos < payload.size()) v.hardware_type = payload[pos++];
  if (pos < payload.size()) v.custom_config = payload[pos++] != 0;
  return v;
}

}  // namespace ddp::bridge
