#pragma once

/// @file
/// A test double of an ActuatorLink, below the VESC protocol: a test sends targets and reads
/// telemetry through the ActuatorBridge on one side, and plays the controller on the other
/// (reads the targets, publishes telemetry). No bytes, threads or clock. The product never
/// uses it: every twin run goes through bridge::VescLink and the byte codec.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>

#include "bridge/core/actuator_link.h"

namespace ddp::bridge {

/// In-memory link with a bounded telemetry queue (a serial buffer also has a size).
class InProcessLink final : public ActuatorLink {
 public:
  /// Keeps at most `telemetry_capacity` unread samples (≥ 1; throws std::invalid_argument
  /// otherwise); beyond that the oldest is dropped, as an overrun receive buffer loses data.
  explicit InProcessLink(std::size_t telemetry_capacity = 256);

  // bridge side
  /// Stores the targets as the latest and counts them.
  void SendTargets(const ActuatorTargets& targets) override;
  /// Oldest unread telemetry sample, first in first out.
  std::optional<MotorTelemetry> PollTelemetry() override;

  // controller side (the test)
  /// The most recent targets sent, or nothing before the first send.
  std::optional<ActuatorTargets> LatestTargets() const { return latest_targets_; }
  /// How many targets have been sent so far.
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
