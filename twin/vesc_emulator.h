#pragma once

/// @file
/// The world's end of the actuator link: what a VESC and the steering servo do with the
/// bridge's targets. ERPM becomes the speed loop's wheel-surface-speed set point, the servo
/// position a steering angle, each through the car's hardware model (models/car.yaml); the
/// measured ERPM goes back as telemetry, as GET_VALUES replies do on the car. Like the
/// firmware, it brakes to a stop when no command arrives for the command timeout.

#include <cstdint>

#include "bridge/in_process_link.h"
#include "twin/car_config.h"
#include "twin/world.h"

namespace ddp::twin {

class VescEmulator final {
 public:
  /// link and world must outlive the emulator.
  VescEmulator(const CarHardware& hardware, bridge::InProcessLink& link, World& world,
               double command_timeout_s = 1.0);

  /// Applies the newest targets to the world's actuators (call before each physics step).
  void Apply(double now);
  /// Publishes the motor's telemetry at `now` (measured ERPM, servo echo, tachometer).
  void Publish(double now);
  /// Whether the command timeout has stopped the motor.
  bool timed_out() const { return timed_out_; }

 private:
  CarHardware hardware_;
  bridge::InProcessLink& link_;
  World& world_;
  double timeout_;
  std::uint64_t seen_sequence_ = 0;
  double last_command_time_ = 0.0;
  double servo_ = 0.0;
  bool timed_out_ = false;
  double tachometer_ = 0.0;  // six counts per electrical revolution, as the firmware counts
  double last_publish_ = 0.0;
};

}  // namespace ddp::twin
