#include "bridge/vesc/vesc_firmware_model.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "bridge/vesc/vesc_commands.h"
#include "bridge/vesc/vesc_errors.h"
#include "bridge/vesc/vesc_frame.h"

namespace ddp::bridge {

VescFirmwareOptions VescFirmwareOptions::ForRelease(VescRelease release) {
  VescFirmwareOptions o;
  o.firmware = FwVersionOfRelease(release);
  // packet.c lost PACKET_RX_TIMEOUT in 5.03: an unfinished frame waits for more bytes
  if (release >= VescRelease{5, 3}) o.half_frame_timeout = std::numeric_limits<double>::infinity();
  return o;
}

VescFirmwareModel::VescFirmwareModel(Transport& transport, const VescFirmwareOptions& options)
    : transport_(transport),
      options_(options),
      layout_(ValuesLayoutFor(options.firmware.major, options.firmware.minor)),
      decoder_(options.half_frame_timeout) {
  if (!(options_.command_timeout >= 0.0) || !std::isfinite(options_.command_timeout)) {
    throw std::invalid_argument("VESC firmware command_timeout must be finite and not negative");
  }
  if (!std::isfinite(options_.timeout_brake_current)) {
    throw std::invalid_argument("VESC firmware timeout_brake_current must be finite");
  }
}

bool VescFirmwareModel::Service(double now) {
  if (!transport_.status().ok) return false;
  // timeout.c checks every 10 ms: by `now` it has fired if it was due, before the frames that
  // arrive at `now` are handled (a reply reports it; a late command resets it again)
  ApplyTimeout(now);
  rx_.clear();
  const bool read_ok = transport_.Read(rx_);
  decoder_.Feed(rx_, now, [this, now](std::span<const std::uint8_t> p) { Handle(p, now); });
  ApplyTimeout(now);
  return read_ok && transport_.status().ok;
}

void VescFirmwareModel::ApplyTimeout(double now) {
  // counted from the last timeout-resetting command
  if (options_.command_timeout > 0.0 && last_command_ && !timed_out_ &&
      now - *last_command_ > options_.command_timeout) {
    timed_out_ = true;
    ++counters_.timeouts;
    command_ = {VescControlMode::kCurrentBrake, options_.timeout_brake_current};
  }
}

void VescFirmwareModel::SetKillSwitch(bool on) {
  kill_switch_ = on;
  if (on) command_ = {};
}

void VescFirmwareModel::Drive(VescControlMode mode, double value, double now) {
  if (!kill_switch_) command_ = {mode, value};
  last_command_ = now;
  timed_out_ = false;
}

bool VescFirmwareModel::Reply() {
  tx_.clear();
  AppendVescFrame(payload_, tx_);
  ++counters_.replies;
  return transport_.Write(tx_);
}

void VescFirmwareModel::Handle(std::span<const std::uint8_t> payload, double now) {
  std::optional<VescCommand> command;
  try {
    command = DecodeCommand(payload);
  } catch (const VescProtocolError&) {
    ++counters_.malformed;
    return;
  }
  if (!command) {
    ++counters_.unknown_ids;
    return;
  }
  std::visit(
      [this, now](const auto& c) {
        using T = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<T, VescFwVersionRequest>) {
          payload_.clear();
          AppendFwVersionReply(options_.firmware, payload_);
          Reply();
        } else if constexpr (std::is_same_v<T, VescGetValuesRequest>) {
          payload_.clear();
          VescValues values = values_;
          values.status = static_cast<std::uint8_t>((timed_out_ ? kVescStatusTimeout : 0) |
                                                    (kill_switch_ ? kVescStatusKillSwitch : 0));
          AppendValuesReply(values, layout_, payload_);
          Reply();
        } else {
          ++counters_.commands;
          if constexpr (std::is_same_v<T, VescSetDuty>) {
            Drive(VescControlMode::kDuty, c.duty, now);
          } else if constexpr (std::is_same_v<T, VescSetCurrent>) {
            Drive(VescControlMode::kCurrent, c.amps, now);
          } else if constexpr (std::is_same_v<T, VescSetCurrentBrake>) {
            Drive(VescControlMode::kCurrentBrake, c.amps, now);
          } else if constexpr (std::is_same_v<T, VescSetRpm>) {
            Drive(VescControlMode::kRpm, c.erpm, now);
          } else if constexpr (std::is_same_v<T, VescSetServoPos>) {
            // servo_simple.c clamps; the servo command does not reset the timeout
            servo_ = std::clamp(c.position, 0.0, 1.0);
          } else {
            static_assert(std::is_same_v<T, VescAlive>);
            last_command_ = now;
            timed_out_ = false;
          }
        }
      },
      *command);
}

}  // namespace ddp::bridge
