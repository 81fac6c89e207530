#include "twin/car/vesc_emulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ddp::twin {
namespace {

bridge::VescFirmwareOptions FirmwareOptions(const CarHardware& hardware,
                                            const VescEmulatorOptions& options) {
  bridge::VescFirmwareOptions o =
      bridge::VescFirmwareOptions::ForRelease(options.release.value_or(hardware.firmware));
  o.command_timeout = options.command_timeout;
  o.timeout_brake_current = options.timeout_brake_current;
  return o;
}

}  // namespace

VescEmulator::VescEmulator(const CarConfig& car, bridge::Transport& transport, World& world,
                           const VescEmulatorOptions& options)
    : hardware_(car.hardware),
      world_(world),
      options_(options),
      latency_(options.actuation_latency.value_or(car.actuation_latency_s)),
      firmware_(transport, FirmwareOptions(car.hardware, options)),
      force_per_amp_(TractiveForceLimit(car.hardware) / car.hardware.motor_current_max) {
  if (!(latency_ >= 0.0) || !std::isfinite(latency_)) {
    throw std::invalid_argument("VESC emulator actuation_latency must be finite and >= 0");
  }
}

bool VescEmulator::Apply(double now) {
  // the motor as the firmware measures it, for the GET_VALUES replies of this step
  const double wheel_speed = world_.Ego().wheel_speed;
  const double erpm = ErpmForSurfaceSpeed(hardware_, wheel_speed);
  tachometer_ += erpm / 60.0 * 6.0 * (now - last_time_);
  last_time_ = now;
  bridge::VescValues v;
  v.erpm = static_cast<std::int32_t>(std::lround(erpm));
  v.tachometer = static_cast<std::int32_t>(std::lround(tachometer_));
  v.tachometer_abs = std::abs(v.tachometer);
  v.input_voltage = options_.input_voltage;
  v.motor_current = world_.drive_force() / force_per_amp_;
  // duty: back-EMF over supply, ERPM / (kv · pole pairs · V)
  v.duty = std::clamp(
      erpm / (hardware_.motor_kv * hardware_.motor_pole_pairs * options_.input_voltage), -1.0, 1.0);
  v.input_current = v.motor_current * std::abs(v.duty);
  v.temp_fet = 25.0;
  v.temp_motor = 25.0;
  firmware_.SetValues(v);
  const bool ok = firmware_.Service(now);

  const bridge::VescMotorCommand motor = firmware_.command();
  const double servo = firmware_.servo().value_or(hardware_.servo_center);
  if (pending_.empty() || !(pending_.back().motor == motor) || pending_.back().servo != servo) {
    pending_.push_back({now + latency_, motor, servo});
  }
  // the newest command whose latency has passed is in force; older ones are done
  while (pending_.size() > 1 && pending_[1].due <= now) pending_.pop_front();
  if (pending_.front().due <= now) Actuate(pending_.front().motor, pending_.front().servo);
  return ok;
}

void VescEmulator::Actuate(const bridge::VescMotorCommand& motor, double servo) {
  if (motor == applied_motor_ && servo == applied_servo_) return;
  applied_motor_ = motor;
  applied_servo_ = servo;
  world_.SetSteering(SteeringForServo(hardware_, servo));
  const double limit = world_.drive_force_limit();
  const double top_speed = SurfaceSpeedForErpm(hardware_, hardware_.erpm_limit);
  switch (motor.mode) {
    case bridge::VescControlMode::kReleased:
      world_.SetDrive(0.0, 0.0);  // motor off: the car coasts
      break;
    case bridge::VescControlMode::kRpm:
      // the speed loop, limited by the motor current limit
      world_.SetDrive(SurfaceSpeedForErpm(hardware_, motor.value), limit);
      break;
    case bridge::VescControlMode::kCurrentBrake:
      // brake current toward standstill; 0 A releases
      world_.SetDrive(0.0, std::abs(motor.value) * force_per_amp_);
      break;
    case bridge::VescControlMode::kCurrent:
      // constant current: push toward the ERPM limit with that force
      world_.SetDrive(motor.value >= 0 ? top_speed : -top_speed,
                      std::abs(motor.value) * force_per_amp_);
      break;
    case bridge::VescControlMode::kDuty:
      // duty sets the voltage: the no-load speed of that fraction of the supply
      world_.SetDrive(
          SurfaceSpeedForErpm(hardware_, motor.value * hardware_.motor_kv *
                                             hardware_.motor_pole_pairs * options_.input_voltage),
          limit);
      break;
  }
}

}  // namespace ddp::twin
