#include "tests/bridge/link/in_process_link.h"

#include <stdexcept>

namespace ddp::bridge {

InProcessLink::InProcessLink(std::size_t telemetry_capacity)
    : telemetry_capacity_(telemetry_capacity) {
  if (telemetry_capacity_ == 0) {
    throw std::invalid_argument("in-process link telemetry_capacity must be at least 1");
  }
}

void InProcessLink::SendTargets(const ActuatorTargets& targets) {
  latest_targets_ = targets;
  ++targets_sequence_;
}

std::optional<MotorTelemetry> InProcessLink::PollTelemetry() {
  if (telemetry_.empty()) return std::nullopt;
  const MotorTelemetry oldest = telemetry_.front();
  telemetry_.pop_front();
  return oldest;
}

void InProcessLink::PublishTelemetry(const MotorTelemetry& telemetry) {
  if (telemetry_.size() == telemetry_capacity_) {
    telemetry_.pop_front();
    ++dropped_telemetry_;
  }
  telemetry_.push_back(telemetry);
}

}  // namespace ddp::bridge
