#pragma once

/// @file
/// A lock-step, in-memory ActuatorLink: the stack sends targets and reads telemetry on one
/// side; the world (the twin's motor emulator) reads the targets and publishes telemetry on
/// the other. No threads and no clock, so a run through it is deterministic.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

#include "bridge/actuator_link.h"

namespace ddp::bridge {

/// In-memory link with a bounded telemetry queue (a serial buffer also has a size).
class InProcessLink final : public ActuatorLink {
 public:
  /// Keeps at most `telemetry_capacity` unread samples (≥ 1; throws std::invalid_argument
  /// otherwise); beyond that the oldest is dropped, as an overrun receive buffer loses data.
  explicit InProcessLink(std::size_t telemetry_capacity = 256);

  // stack side
  /// Stores the targets as the latest and counts them.
  void SendTargets(const ActuatorTargets& targets) override;
  /// Oldest unread telemetry sample, first in first out.
  std::optional<MotorTelemetry> PollTelemetry() override;

  // world side
  /// The most recent targets sent, or nothing before the first send.
  std::optional<ActuatorTargets> LatestTargets() const { return latest_targets_; }
  /// How many targets have been sent so far; the world compares it between its steps to
  /// tell a fresh command from a stale one (to emulate the firmware's command timeout).
  std::uint64_t targets_sequence() const { return targets_sequence_; }
  /// Queues a telemetry sample for the stack to read.
  void PublishTelemetry(const MotorTelemetry& telemetry);

  /// Unread samples in the queue.
  std::size_t pending_telemetry() const { return telemetry_.size(); }
  /// Samples dropped because the stack did not read them in time.
  std::uint64_t dropped_telemetry() const { return dropped_telemetry_; }

 private:
  std::size_t telemetry_capacity_;
  std::optional<ActuatorTargets> latest_targets_;
  std::uint64_t targets_sequence_ = 0;
  std::deque<MotorTelemetry> telemetry_;
  std::uint64_t dropped_telemetry_ = 0;
};

}  // namespace ddp::bridge
