#pragma once

/// @file
/// The world's end of the VESC link: the motor controller and steering servo of the car, as
/// bytes. Frames arrive on a Transport (the twin's MemoryPipe, or a pty when rehearsing the
/// real car's path); bridge::VescFirmwareModel decodes them as the firmware does, applies its
/// command timeout and answers FW_VERSION and GET_VALUES; this class turns the command in force
/// into MuJoCo actuator inputs through the car's hardware model (models/car.yaml) and fills the
/// GET_VALUES reply from the simulated motor (ERPM, tachometer, currents, duty, voltage).

#include <cstdint>
#include <deque>
#include <optional>

#include "bridge/transport/transport.h"
#include "bridge/vesc/vesc_firmware_model.h"
#include "twin/car/car_config.h"
#include "twin/world/world.h"

namespace ddp::twin {

/// What the emulated controller is like.
struct VescEmulatorOptions {
  /// The firmware release it speaks (its FW_VERSION and GET_VALUES replies, its framing);
  /// nothing: the car's, car.yaml `hardware.firmware` (`twin run --vesc-firmware` sets it).
  std::optional<bridge::VescRelease> release;
  double command_timeout = 1.0;        ///< s, the app setting timeout_msec; 0 disables it
  double timeout_brake_current = 0.0;  ///< A applied when it fires; 0 releases (coasts)
  double input_voltage = 11.1;         ///< V, a 3S LiPo (the twin models no sag)
  /// Delay between a command's arrival and its effect on the motor (s, ≥ 0): actuation
  /// latency of the real car's controller and drive train. Unset: the car's calibrated
  /// latency (CarConfig::actuation_latency_s), so every run exercises it; a robustness study
  /// (`twin report --latency`, `twin run --vesc-latency`) sets its own level instead.
  std::optional<double> actuation_latency;
};

class VescEmulator final {
 public:
  /// transport and world must outlive the emulator. Throws what VescFirmwareModel throws for
  /// bad firmware options, std::invalid_argument for a negative or non-finite latency.
  VescEmulator(const CarConfig& car, bridge::Transport& transport, World& world,
               const VescEmulatorOptions& options = {});

  /// The latency in force (s): the options' or, unset, the car's calibrated one.
  double actuation_latency() const { return latency_; }

  /// One step of the controller at `now`: the motor's values for the next GET_VALUES reply,
  /// the frames that arrived, and the actuator inputs of the command in force. CarLink calls
  /// it as the world's controller (before each physics step) and when a poll goes out.
  /// False once the transport has failed.
  bool Apply(double now);

  /// Whether the firmware's command timeout has stopped the motor.
  bool timed_out() const { return firmware_.timed_out(); }
  /// The controller's kill switch (a FW 5.03+ reply reports it): on, the motor is released.
  void SetKillSwitch(bool on) { firmware_.SetKillSwitch(on); }
  const bridge::VescFirmwareModel& firmware() const { return firmware_; }

 private:
  struct Pending {
    double due;
    bridge::VescMotorCommand motor;
    double servo;
  };
  void Actuate(const bridge::VescMotorCommand& motor, double servo);

  CarHardware hardware_;
  World& world_;
  VescEmulatorOptions options_;
  double latency_ = 0.0;
  bridge::VescFirmwareModel firmware_;
  double force_per_amp_ = 0.0;  // N at the tyres per A of motor current
  double tachometer_ = 0.0;     // six counts per electrical revolution, as the firmware counts
  double last_time_ = 0.0;
  std::deque<Pending> pending_;  // commands on their way through the actuation latency
  bridge::VescMotorCommand applied_motor_;
  double applied_servo_ = -1.0;
};

}  // namespace ddp::twin
