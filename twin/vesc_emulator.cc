#include "twin/vesc_emulator.h"

#include <cmath>

namespace ddp::twin {

VescEmulator::VescEmulator(const CarHardware& hardware, bridge::InProcessLink& link, World& world,
                           double command_timeout_s)
    : hardware_(hardware),
      link_(link),
      world_(world),
      timeout_(command_timeout_s),
      servo_(hardware.servo_center) {}

void VescEmulator::Apply(double now) {
  const std::optional<bridge::ActuatorTargets> targets = link_.LatestTargets();
  if (link_.targets_sequence() != seen_sequence_ && targets) {
    seen_sequence_ = link_.targets_sequence();
    last_command_time_ = now;
    timed_out_ = false;
    servo_ = targets->servo;
    world_.SetTargets(SurfaceSpeedForErpm(hardware_, targets->erpm),
                      SteeringForServo(hardware_, servo_));
    return;
  }
  if (!timed_out_ && seen_sequence_ > 0 && now - last_command_time_ > timeout_) {
    // firmware command timeout: stop the motor, hold the servo where it was
    timed_out_ = true;
    world_.SetTargets(0.0, SteeringForServo(hardware_, servo_));
  }
}

void VescEmulator::Publish(double now) {
  const double erpm = ErpmForSurfaceSpeed(hardware_, world_.Ego().wheel_speed);
  // six commutation steps per electrical revolution, as the firmware's tachometer counts
  tachometer_ += erpm / 60.0 * 6.0 * (now - last_publish_);
  last_publish_ = now;
  bridge::MotorTelemetry t;
  t.stamp = now;
  t.erpm = erpm;
  t.servo = servo_;
  t.tachometer = static_cast<std::int32_t>(std::lround(tachometer_));
  t.input_voltage = 11.1;  // nominal 3S LiPo; the twin models no battery sag
  link_.PublishTelemetry(t);
}

}  // namespace ddp::twin
