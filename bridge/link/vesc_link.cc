#include "bridge/link/vesc_link.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include "bridge/vesc/vesc_errors.h"

namespace ddp::bridge {
namespace {

void RequirePositive(double value, const char* field) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(std::string("VESC link ") + field + " must be positive and finite");
  }
}

std::string Seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f s", s);
  return text;
}

}  // namespace

void BoundRepliesFor(const AckermannCalibration& calibration, VescLinkOptions& options) {
  const double offset = calibration.speed_to_erpm_offset;
  const double erpm_limit =
      std::max(std::abs(calibration.erpm_max - offset), std::abs(calibration.erpm_min - offset));
  options.max_reply_erpm = kReplySpeedFactor * erpm_limit;
  options.max_reply_erpm_rate = kReplyAcceleration * std::abs(calibration.speed_to_erpm_gain);
}

LinkLostError::LinkLostError(LinkStatus status)
    : std::runtime_error(status.reason), status_(std::move(status)) {}

VescLink::VescLink(Transport& transport, Clock clock, const VescLinkOptions& options)
    : transport_(transport), clock_(std::move(clock)), options_(options) {
  if (!clock_) throw std::invalid_argument("VESC link needs a clock");
  RequirePositive(options_.poll_period, "poll_period");
  RequirePositive(options_.telemetry_deadline, "telemetry_deadline");
  RequirePositive(options_.connect_deadline, "connect_deadline");
  RequirePositive(options_.brake_below_erpm, "brake_below_erpm");
  RequirePositive(options_.stale_command_after, "stale_command_after");
  RequirePositive(options_.stop_hold, "stop_hold");
  RequirePositive(options_.max_reply_erpm, "max_reply_erpm");
  RequirePositive(options_.max_reply_erpm_rate, "max_reply_erpm_rate");
  if (!(options_.brake_current >= 0.0) || !std::isfinite(options_.brake_current)) {
    throw std::invalid_argument("VESC link brake_current must be finite and not negative");
  }
  if (!std::isfinite(options_.erpm_at_rest)) {
    throw std::invalid_argument("VESC link erpm_at_rest must be finite");
  }
  if (options_.telemetry_capacity == 0) {
    throw std::invalid_argument("VESC link telemetry_capacity must be at least 1");
  }
  if (options_.max_rejected_in_a_row == 0) {
    throw std::invalid_argument("VESC link max_rejected_in_a_row must be at least 1");
  }
  // fail on a bad brake current now, not in the middle of a stop
  (void)EncodeCommandFrame(VescSetCurrentBrake{options_.brake_current});
  started_ = clock_();
  next_poll_ = started_;
  last_send_ = started_;
  Service();
}

VescLink::~VescLink() {
  if (status_.state == LinkState::kReady) {
    Emit({VescSetCurrentBrake{options_.brake_current}});
  }
}

bool VescLink::Down() const {
  return status_.state == LinkState::kLost || status_.state == LinkState::kFailedToStart;
}

void VescLink::GoDown(LinkState state, std::string reason, bool writable) {
  const bool was_ready = status_.state == LinkState::kReady;
  status_ = {state, std::move(reason), ControllerStop::kNone};
  telemetry_.clear();
  lost_at_ = now_;
  // after a read fault or silence the stop is still tried: the device may well hear it
  if (was_ready && writable) {
    tx_.clear();
    AppendCommandFrame(VescSetCurrentBrake{options_.brake_current}, tx_);
    stop_written_ = transport_.Write(tx_);
  }
}

void VescLink::Stop(const std::string& reason) {
  if (Down()) return;
  now_ = clock_();
  GoDown(status_.state == LinkState::kReady ? LinkState::kLost : LinkState::kFailedToStart, reason);
}

bool VescLink::Emit(std::initializer_list<VescCommand> commands) {
  tx_.clear();
  for (const VescCommand& c : commands) AppendCommandFrame(c, tx_);
  return transport_.Write(tx_);
}

const LinkStatus& VescLink::Service() {
  now_ = clock_();
  if (Down()) {
    if (stop_written_ && !released_ && now_ - lost_at_ >= options_.stop_hold) {
      released_ = true;
      Emit({VescSetCurrent{0.0}});
    }
    return status_;
  }
  const LinkState failure =
      status_.state == LinkState::kReady ? LinkState::kLost : LinkState::kFailedToStart;
  rx_.clear();
  const bool read_ok = transport_.Read(rx_);
  // replies read before a fault still count
  decoder_.Feed(rx_, now_, [this](std::span<const std::uint8_t> p) { HandleReply(p); });
  if (Down()) return status_;
  if (!read_ok) {
    GoDown(failure, transport_.status().error);
    return status_;
  }
  // a quarter-period of slack: an owner ticking at the poll rate polls every tick even when
  // its clock lands an ulp (or some jitter) before the schedule; the schedule keeps the rate
  const bool poll_due = now_ + 0.25 * options_.poll_period >= next_poll_;
  if (poll_due) next_poll_ = std::max(next_poll_ + options_.poll_period, now_);
  if (status_.state == LinkState::kStarting) {
    if (now_ - started_ > options_.connect_deadline) {
      GoDown(LinkState::kFailedToStart, transport_.name() + ": no FW_VERSION reply within " +
                                            Seconds(options_.connect_deadline) +
                                            " (is it a VESC?)");
    } else if (poll_due) {
      ++polls_sent_;
      if (!Emit({VescFwVersionRequest{}})) GoDown(failure, transport_.status().error, false);
    }
    return status_;
  }
  if (now_ - last_reply_ > options_.telemetry_deadline) {
    GoDown(LinkState::kLost, transport_.name() + ": no GET_VALUES reply for " +
                                 Seconds(now_ - last_reply_) + " (deadline " +
                                 Seconds(options_.telemetry_deadline) + ")");
    return status_;
  }
  if (now_ - last_send_ > options_.stale_command_after && now_ >= next_stale_brake_) {
    // the owner stopped sending: brake rather than let the firmware's timeout coast
    next_stale_brake_ = now_ + options_.poll_period;
    if (!Emit({VescSetCurrentBrake{options_.brake_current}})) {
      GoDown(LinkState::kLost, transport_.status().error, false);
      return status_;
    }
    if (!driving_since_) driving_since_ = now_;  // a brake resets the firmware's timeout too
  }
  if (poll_due) {
    ++polls_sent_;
    if (!Emit({VescGetValuesRequest{}})) GoDown(failure, transport_.status().error, false);
  }
  return status_;
}

void VescLink::HandleReply(std::span<const std::uint8_t> payload) {
  if (Down()) return;
  const std::uint8_t id = payload[0];
  if (id == static_cast<std::uint8_t>(VescCommandId::kFwVersion) &&
      status_.state == LinkState::kStarting) {
    VescFwVersion version;
    try {
      version = DecodeFwVersionReply(payload);
      (void)ValuesLayoutFor(version.major, version.minor);  // throws for an unknown release
    } catch (const VescUnsupportedFirmware& e) {
      GoDown(LinkState::kFailedToStart, transport_.name() + ": " + e.what());
      return;
    } catch (const VescProtocolError&) {
      ++ignored_replies_;
      return;
    }
    firmware_ = version;
    status_ = {LinkState::kReady, {}, ControllerStop::kNone};
    last_reply_ = now_;
    next_poll_ = now_;  // the first GET_VALUES goes out with this service
    return;
  }
  if (id == static_cast<std::uint8_t>(VescCommandId::kGetValues) &&
      status_.state == LinkState::kReady) {
    VescValues values;
    try {
      values = DecodeValuesReply(payload);
    } catch (const VescProtocolError&) {
      ++ignored_replies_;
      return;
    }
    // an impossible reply still shows the controller is alive; its content is not trusted
    last_reply_ = now_;
    if (values.fault_code != 0) ++fault_replies_[values.fault_code];
    if (const ControllerStop stop = StopReported(values); stop != ControllerStop::kNone) {
      GoDown(LinkState::kLost,
             transport_.name() + ": the controller reports " +
                 (stop == ControllerStop::kKillSwitch
                      ? "its kill switch active"
                      : "its command timeout fired (the drive commands do not reach it)"));
      status_.controller_stop = stop;
      return;
    }
    if (!Believable(values.erpm)) {
      ++rejected_replies_;
      if (++rejected_in_a_row_ >= options_.max_rejected_in_a_row) {
        GoDown(LinkState::kLost, transport_.name() + ": " + std::to_string(rejected_in_a_row_) +
                                     " GET_VALUES replies in a row beyond the car's speed or "
                                     "acceleration (last ERPM " +
                                     std::to_string(values.erpm) + ")");
      }
      return;
    }
    rejected_in_a_row_ = 0;
    MotorTelemetry t;
    t.stamp = now_;
    t.erpm = values.erpm;
    t.servo = servo_sent_;
    t.tachometer = values.tachometer;
    t.input_voltage = values.input_voltage;
    t.motor_current = values.motor_current;
    t.input_current = values.input_current;
    t.duty = values.duty;
    t.fault_code = values.fault_code;
    if (telemetry_.size() == options_.telemetry_capacity) {
      telemetry_.pop_front();
      ++dropped_telemetry_;
    }
    telemetry_.push_back(t);
    accepted_ = t;
    return;
  }
  ++ignored_replies_;
}

ControllerStop VescLink::StopReported(const VescValues& values) const {
  if (!values.status) return ControllerStop::kNone;  // before 5.03: no status byte
  if ((*values.status & kVescStatusKillSwitch) != 0) return ControllerStop::kKillSwitch;
  // a reply to a poll sent before the first drive frame can show the timeout of an idle
  // controller: heed it only once replies have had the telemetry deadline to catch up
  const bool heeded = driving_since_ && now_ - *driving_since_ >= options_.telemetry_deadline;
  if ((*values.status & kVescStatusTimeout) != 0 && heeded) return ControllerStop::kCommandTimeout;
  return ControllerStop::kNone;
}

bool VescLink::Believable(double erpm) const {
  if (!(std::abs(erpm - options_.erpm_at_rest) <= options_.max_reply_erpm)) return false;
  if (!accepted_) return true;
  // replies answer polls a period apart, whenever they are read: two can arrive in one read
  const double dt = std::max(now_ - accepted_->stamp, options_.poll_period);
  return std::abs(erpm - accepted_->erpm) <= options_.max_reply_erpm_rate * dt;
}

void VescLink::SendTargets(const ActuatorTargets& targets) {
  if (!std::isfinite(targets.erpm) || !std::isfinite(targets.servo)) {
    throw std::invalid_argument("VESC link targets must be finite");
  }
  const double erpm = std::trunc(targets.erpm);
  if (std::abs(erpm) > static_cast<double>(std::numeric_limits<std::int32_t>::max())) {
    throw std::invalid_argument("VESC link ERPM target " + std::to_string(targets.erpm) +
                                " does not fit SET_RPM");
  }
  Service();
  if (Down()) throw LinkLostError(status_);
  last_send_ = now_;
  if (status_.state == LinkState::kStarting) return;
  // the firmware clamps to [0, 1] too; clamping here keeps the telemetry echo truthful
  const double servo = std::clamp(targets.servo, 0.0, 1.0);
  const bool at_rest = std::abs(targets.erpm - options_.erpm_at_rest) < options_.brake_below_erpm;
  const VescCommand drive = at_rest ? VescCommand{VescSetCurrentBrake{options_.brake_current}}
                                    : VescCommand{VescSetRpm{static_cast<std::int32_t>(erpm)}};
  if (!Emit({drive, VescSetServoPos{servo}})) {
    GoDown(LinkState::kLost, transport_.status().error, false);
    throw LinkLostError(status_);
  }
  if (!driving_since_) driving_since_ = now_;
  servo_sent_ = servo;
}

std::optional<MotorTelemetry> VescLink::PollTelemetry() {
  if (telemetry_.empty()) Service();
  if (Down()) throw LinkLostError(status_);
  if (telemetry_.empty()) return std::nullopt;
  const MotorTelemetry oldest = telemetry_.front();
  telemetry_.pop_front();
  return oldest;
}

}  // namespace ddp::bridge
