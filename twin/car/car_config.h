#pragma once

/// @file
/// The car's calibration file (models/car.yaml): the bridge's vesc_ackermann numbers, what the
/// real hardware does with ERPM and servo commands (the twin's VESC + servo emulation), and the
/// body geometry the planner needs (vesc-protocol.md, "vesc_ackermann mapping").

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "bridge/core/ackermann_calibration.h"
#include "bridge/vesc/vesc_fw_version.h"

namespace ddp::twin {

/// The ranges every field of models/car.yaml must lie in (models/README.md lists them), each
/// wide around a 1/10-scale car (the shipped values in brackets) and tight enough that every
/// car the file can describe is one the run can drive: a value outside is an InputError
/// naming the file and the field ("car.yaml: hardware.wheel_radius: must be in [0.01, 0.5] m,
/// got 2"), before the run, never a failure deep inside it.
namespace car_limits {
inline constexpr double kMinErpmGain = 100.0;  ///< |speed_to_erpm_gain| (4614 ERPM per m/s)
inline constexpr double kMaxErpmGain = 1e5;
inline constexpr double kMaxErpmOffset = 5000.0;  ///< |speed_to_erpm_offset| (0 ERPM)
/// |steering_angle_to_servo_gain| (0.8355 servo units per rad); |hardware.servo_rad_per_unit|
/// (1.197) lies in the inverse range.
inline constexpr double kMinServoGain = 0.1;
inline constexpr double kMaxServoGain = 10.0;
inline constexpr double kMinErpmLimit = 1000.0;  ///< both erpm_limit fields (23250 ERPM)
inline constexpr double kMaxErpmLimit = 1e5;
inline constexpr double kMinWheelbase = 0.05;  ///< m (0.3302)
inline constexpr double kMaxWheelbase = 2.0;
inline constexpr double kMinSteeringAngle = 0.01;   ///< rad, both max_steering_angle (0.4189)
inline constexpr double kMaxSteeringAngle = 1.2;    ///< about 69°, past any Ackermann linkage
inline constexpr std::int64_t kMaxPolePairs = 100;  ///< motor_pole_pairs 1.. (2)
inline constexpr double kMinGearRatio = 1.0;        ///< motor turns per wheel turn (12.0794)
inline constexpr double kMaxGearRatio = 100.0;
inline constexpr double kMinWheelRadius = 0.01;  ///< m (0.05)
inline constexpr double kMaxWheelRadius = 0.5;
inline constexpr double kMinMotorKv = 100.0;  ///< rpm per volt (3500)
inline constexpr double kMaxMotorKv = 10000.0;
inline constexpr double kMinMotorCurrent = 1.0;  ///< A (35)
inline constexpr double kMaxMotorCurrent = 300.0;
inline constexpr double kMinSteeringRate = 0.1;  ///< rad/s (3.2)
inline constexpr double kMaxSteeringRate = 50.0;
/// m: footprint length and width, track (0.58, 0.31, 0.24); kMaxFootprint also bounds
/// |rear_axle_to_centre| (0.1651).
inline constexpr double kMinFootprint = 0.05;
inline constexpr double kMaxFootprint = 2.0;
/// s: calibration.speed_loop_time_constant_s and every spread of the stand's measurements
/// (`twin calibrate`; 0.05 s): a speed loop slower than this is not one a planner can track.
inline constexpr double kMaxSpeedLoopTimeConstant = 2.0;
/// calibration.speed_loop_overshoot and its spread, a fraction of the step (0): past it the
/// loop rings rather than settles.
inline constexpr double kMaxSpeedLoopOvershoot = 2.0;
/// geometry.world_scale (0.1): a model is never larger than the real car; 1/1000 is below any
/// model kit.
inline constexpr double kMinWorldScale = 0.001;
inline constexpr double kMaxWorldScale = 1.0;
/// The hardware's top speed (m/s; 5.04): erpm_limit through the motor, gear and wheel. The
/// planner's own v_max range ends at 30 m/s (planner/core/problem_validation.h).
inline constexpr double kMaxTopSpeed = 30.0;
}  // namespace car_limits

/// vesc_ackermann calibration, as the bridge takes it (the file's `erpm_limit` L becomes
/// erpm_min = −L, erpm_max = L).
using CarCalibration = bridge::AckermannCalibration;

/// The emulated VESC's release when car.yaml names none: 6.05, what most cars run today
/// (vesc-protocol.md, "FW 5.03 – 7.00").
inline constexpr bridge::VescRelease kDefaultVescRelease{6, 5};

/// What the car does with a command: the motor, drive train and steering linkage.
struct CarHardware {
  int motor_pole_pairs = 0;         ///< ERPM = mechanical rpm · pole pairs
  double gear_ratio = 0.0;          ///< motor turns per wheel turn
  double wheel_radius = 0.0;        ///< m
  double erpm_limit = 0.0;          ///< firmware limit on |ERPM|
  double motor_kv = 0.0;            ///< rpm per volt
  double motor_current_max = 0.0;   ///< A
  double servo_center = 0.0;        ///< servo position of straight wheels
  double servo_rad_per_unit = 0.0;  ///< steering angle per servo unit (rad, ≠ 0)
  double max_steering_angle = 0.0;  ///< rad, where the linkage stops
  double steering_rate = 0.0;       ///< rad/s, servo no-load slew rate
  /// The VESC's firmware release (`firmware: "6.05"`, optional): what the twin's emulator
  /// speaks. Any release of FW 3.60–7.00; a current one when the file names none.
  bridge::VescRelease firmware = kDefaultVescRelease;
};

/// `text` as a supported VESC release ("5.02", "6.05"; FW 3.60–7.00), or nothing.
std::optional<bridge::VescRelease> ParseVescRelease(const std::string& text);

/// The body as the planner sees it.
struct CarGeometry {
  double footprint_length = 0.0;     ///< m
  double footprint_width = 0.0;      ///< m
  double rear_axle_to_centre = 0.0;  ///< m, rear axle forward to the footprint centre
  double track = 0.0;                ///< m
  /// The car's scale to a full-size one (0.1 for a 1/10 model): the world's agents are drawn
  /// to it (a pedestrian 1.7 m × scale tall). In [0.001, 1]; optional in car.yaml, 0.1 (this
  /// project's 1/10 car) when absent.
  double world_scale = 0.1;
};

/// All of models/car.yaml.
struct CarConfig {
  CarCalibration calibration;
  /// calibration.actuation_latency_s: command to motion (s, in [0, 0.5]), measured on the
  /// stand (models/README.md). The stack plans for it; the twin's VESC emulates it by default.
  double actuation_latency_s = 0.0;
  /// What the stand measured besides the latency (`twin calibrate` writes them; optional,
  /// documented in models/README.md). No run reads them: they describe the car.
  std::optional<double> actuation_latency_spread_s;         ///< s, over the repeated steps
  std::optional<double> speed_loop_time_constant_s;         ///< s, the speed loop's first-order lag
  std::optional<double> speed_loop_time_constant_spread_s;  ///< s
  std::optional<double> speed_loop_overshoot;               ///< fraction of the step past the level
  std::optional<double> speed_loop_overshoot_spread;        ///< fraction
  CarHardware hardware;
  CarGeometry geometry;
};

/// Parses and validates a car YAML (every key known, every value within car_limits, and the
/// cross-field checks: servo_min < servo_max with the straight-ahead offset between them, the
/// calibration's erpm_limit <= the hardware's, the top speed, the rear axle inside the
/// footprint, the track within its width); InputError names the file as given and the field.
CarConfig LoadCarConfig(const std::filesystem::path& file);
/// The same checks on car YAML text (a record's copy of car.yaml); file_label names it in
/// errors.
CarConfig ParseCarConfig(const std::string& text, const std::string& file_label);

/// VESC speed loop set point: the wheel surface speed (m/s) a SET_RPM command asks for, with
/// |ERPM| clamped to the firmware limit.
double SurfaceSpeedForErpm(const CarHardware& hw, double erpm);

/// ERPM the motor turns at for a wheel surface speed (m/s): the VESC's measured ERPM.
double ErpmForSurfaceSpeed(const CarHardware& hw, double surface_speed);

/// Steering angle (rad) the servo and linkage hold for a SET_SERVO_POS position (clamped to
/// [0, 1], then to ±max_steering_angle).
double SteeringForServo(const CarHardware& hw, double servo);

/// Largest tractive force at the tyres (N): motor current limit · Kt · gear ratio / radius.
double TractiveForceLimit(const CarHardware& hw);

}  // namespace ddp::twin
