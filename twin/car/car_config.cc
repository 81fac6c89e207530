#include "twin/car/car_config.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>

#include "bridge/vesc/vesc_errors.h"
#include "bridge/vesc/vesc_values.h"
#include "twin/io/number_format.h"
#include "twin/io/yaml_fields.h"

namespace ddp::twin {
namespace {

// Values in messages as the scenario's are written: ten significant digits at most, so a
// 300-digit number in the file is "1e+300" in the message.
std::string Fmt(double v) { return FormatGeneral(v, 10); }

// "[lo, hi] unit" (no unit for a ratio)
std::string Range(double lo, double hi, const std::string& unit) {
  return "[" + Fmt(lo) + ", " + Fmt(hi) + "]" + (unit.empty() ? "" : " " + unit);
}

// A car limit (car_config.h's car_limits, models/README.md): "must be in [lo, hi] unit, got v".
double InRange(const Field& f, double lo, double hi, const char* unit) {
  const double v = f.Number();
  if (!(v >= lo && v <= hi)) f.Fail("must be in " + Range(lo, hi, unit) + ", got " + Fmt(v));
  return v;
}

// A gain whose sign is the wiring's (a servo mounted the other way round): |v| in [lo, hi].
double MagnitudeInRange(const Field& f, double lo, double hi, const char* unit) {
  const double v = f.Number();
  if (!(std::abs(v) >= lo && std::abs(v) <= hi)) {
    f.Fail("must have a magnitude in " + Range(lo, hi, unit) + ", got " + Fmt(v));
  }
  return v;
}

// the checks of LoadCarConfig and ParseCarConfig, on the parsed document
CarConfig CarConfigOf(const Field& root) {
  namespace lim = car_limits;
  if (!root.IsMap()) root.Fail("expected a mapping of keys to values at the top level");
  // every key of the car file has a meaning: an unknown one is refused, not ignored
  root.CheckOnlyKeys({"calibration", "hardware", "geometry"});
  CarConfig c;

  const Field cal = root.Get("calibration");
  cal.CheckOnlyKeys({"speed_to_erpm_gain", "speed_to_erpm_offset", "steering_angle_to_servo_gain",
                     "steering_angle_to_servo_offset", "servo_min", "servo_max", "erpm_limit",
                     "wheelbase", "max_steering_angle", "actuation_latency_s",
                     "actuation_latency_spread_s", "speed_loop_time_constant_s",
                     "speed_loop_time_constant_spread_s", "speed_loop_overshoot",
                     "speed_loop_overshoot_spread"});
  CarCalibration& k = c.calibration;
  k.speed_to_erpm_gain = MagnitudeInRange(cal.Get("speed_to_erpm_gain"), lim::kMinErpmGain,
                                          lim::kMaxErpmGain, "ERPM per m/s");
  k.speed_to_erpm_offset =
      InRange(cal.Get("speed_to_erpm_offset"), -lim::kMaxErpmOffset, lim::kMaxErpmOffset, "ERPM");
  k.steering_angle_to_servo_gain =
      MagnitudeInRange(cal.Get("steering_angle_to_servo_gain"), lim::kMinServoGain,
                       lim::kMaxServoGain, "servo units per rad");
  k.steering_angle_to_servo_offset =
      InRange(cal.Get("steering_angle_to_servo_offset"), 0.0, 1.0, "(servo position)");
  k.servo_min = InRange(cal.Get("servo_min"), 0.0, 1.0, "(servo position)");
  k.servo_max = InRange(cal.Get("servo_max"), 0.0, 1.0, "(servo position)");
  if (!(k.servo_min < k.servo_max)) {
    cal.Get("servo_max").Fail("need 0 <= servo_min < servo_max <= 1");
  }
  if (k.steering_angle_to_servo_offset < k.servo_min ||
      k.steering_angle_to_servo_offset > k.servo_max) {
    cal.Get("steering_angle_to_servo_offset")
        .Fail("must lie in [servo_min, servo_max] = [" + Fmt(k.servo_min) + ", " +
              Fmt(k.servo_max) + "] (straight ahead must be a position the bridge sends)");
  }
  const Field cal_erpm = cal.Get("erpm_limit");
  const double erpm_limit = InRange(cal_erpm, lim::kMinErpmLimit, lim::kMaxErpmLimit, "ERPM");
  k.erpm_min = -erpm_limit;
  k.erpm_max = erpm_limit;
  k.wheelbase = InRange(cal.Get("wheelbase"), lim::kMinWheelbase, lim::kMaxWheelbase, "m");
  k.max_steering_angle =
      InRange(cal.Get("max_steering_angle"), lim::kMinSteeringAngle, lim::kMaxSteeringAngle, "rad");
  // beyond half a second a 10 Hz planner's commands would act five cycles late: a car that
  // slow needs its controller fixed, not compensated
  c.actuation_latency_s = InRange(cal.Get("actuation_latency_s"), 0.0, 0.5, "s");
  // the stand's other measurements (`twin calibrate`): optional, each within its range
  const auto optional_in = [&cal](const char* key, double hi, const char* unit) {
    const std::optional<Field> f = cal.Find(key);
    return f ? std::optional<double>(InRange(*f, 0.0, hi, unit)) : std::nullopt;
  };
  c.actuation_latency_spread_s = optional_in("actuation_latency_spread_s", 0.5, "s");
  c.speed_loop_time_constant_s =
      optional_in("speed_loop_time_constant_s", lim::kMaxSpeedLoopTimeConstant, "s");
  c.speed_loop_time_constant_spread_s =
      optional_in("speed_loop_time_constant_spread_s", lim::kMaxSpeedLoopTimeConstant, "s");
  c.speed_loop_overshoot = optional_in("speed_loop_overshoot", lim::kMaxSpeedLoopOvershoot, "");
  c.speed_loop_overshoot_spread =
      optional_in("speed_loop_overshoot_spread", lim::kMaxSpeedLoopOvershoot, "");

  const Field hw = root.Get("hardware");
  hw.CheckOnlyKeys({"motor_pole_pairs", "gear_ratio", "wheel_radius", "erpm_limit", "motor_kv",
                    "motor_current_max", "servo_center", "servo_rad_per_unit", "max_steering_angle",
                    "steering_rate", "firmware"});
  CarHardware& h = c.hardware;
  const Field pole_pairs = hw.Get("motor_pole_pairs");
  const std::int64_t pp = pole_pairs.Integer();
  if (pp < 1 || pp > lim::kMaxPolePairs) {
    pole_pairs.Fail("must be a whole number in 1.." + std::to_string(lim::kMaxPolePairs));
  }
  h.motor_pole_pairs = static_cast<int>(pp);
  h.gear_ratio = InRange(hw.Get("gear_ratio"), lim::kMinGearRatio, lim::kMaxGearRatio, "");
  h.wheel_radius = InRange(hw.Get("wheel_radius"), lim::kMinWheelRadius, lim::kMaxWheelRadius, "m");
  const Field hw_erpm = hw.Get("erpm_limit");
  h.erpm_limit = InRange(hw_erpm, lim::kMinErpmLimit, lim::kMaxErpmLimit, "ERPM");
  h.motor_kv = InRange(hw.Get("motor_kv"), lim::kMinMotorKv, lim::kMaxMotorKv, "rpm per volt");
  h.motor_current_max =
      InRange(hw.Get("motor_current_max"), lim::kMinMotorCurrent, lim::kMaxMotorCurrent, "A");
  h.servo_center = InRange(hw.Get("servo_center"), 0.0, 1.0, "(servo position)");
  h.servo_rad_per_unit = MagnitudeInRange(hw.Get("servo_rad_per_unit"), 1.0 / lim::kMaxServoGain,
                                          1.0 / lim::kMinServoGain, "rad per servo unit");
  h.max_steering_angle =
      InRange(hw.Get("max_steering_angle"), lim::kMinSteeringAngle, lim::kMaxSteeringAngle, "rad");
  h.steering_rate =
      InRange(hw.Get("steering_rate"), lim::kMinSteeringRate, lim::kMaxSteeringRate, "rad/s");

  // the bridge never asks for more than the firmware does: above it the car would not follow
  if (erpm_limit > h.erpm_limit) {
    cal_erpm.Fail("must be <= hardware.erpm_limit (" + Fmt(h.erpm_limit) + "), got " +
                  Fmt(erpm_limit));
  }
  const double top_speed = SurfaceSpeedForErpm(h, h.erpm_limit);
  if (top_speed > lim::kMaxTopSpeed) {
    hw_erpm.Fail("gives a top speed of " + Fmt(top_speed) + " m/s with this motor, gear and " +
                 "wheel, more than the car limit of " + Fmt(lim::kMaxTopSpeed) + " m/s");
  }
  if (const std::optional<Field> fw = hw.Find("firmware")) {
    const std::optional<bridge::VescRelease> release = ParseVescRelease(fw->String());
    if (!release) fw->Fail("must be a VESC firmware release of 3.60 to 7.00, as \"6.05\"");
    h.firmware = *release;
  }

  const Field geo = root.Get("geometry");
  geo.CheckOnlyKeys(
      {"footprint_length", "footprint_width", "rear_axle_to_centre", "track", "world_scale"});
  CarGeometry& g = c.geometry;
  g.footprint_length =
      InRange(geo.Get("footprint_length"), lim::kMinFootprint, lim::kMaxFootprint, "m");
  g.footprint_width =
      InRange(geo.Get("footprint_width"), lim::kMinFootprint, lim::kMaxFootprint, "m");
  const Field centre = geo.Get("rear_axle_to_centre");
  g.rear_axle_to_centre = InRange(centre, -lim::kMaxFootprint, lim::kMaxFootprint, "m");
  if (std::abs(g.rear_axle_to_centre) > g.footprint_length / 2) {
    centre.Fail("puts the rear axle outside the footprint (|value| <= footprint_length / 2 = " +
                Fmt(g.footprint_length / 2) + " m), got " + Fmt(g.rear_axle_to_centre));
  }
  const Field track = geo.Get("track");
  g.track = InRange(track, lim::kMinFootprint, lim::kMaxFootprint, "m");
  if (g.track > g.footprint_width) {
    track.Fail("must be <= footprint_width (" + Fmt(g.footprint_width) + " m), got " +
               Fmt(g.track));
  }
  // optional: a car.yaml written before the twin drew to scale is a 1/10 car's (the default)
  if (const std::optional<Field> scale = geo.Find("world_scale")) {
    g.world_scale = InRange(*scale, lim::kMinWorldScale, lim::kMaxWorldScale, "");
  }
  return c;
}

}  // namespace

CarConfig LoadCarConfig(const std::filesystem::path& file) {
  return CarConfigOf(Field::Load(file));
}

CarConfig ParseCarConfig(const std::string& text, const std::string& file_label) {
  return CarConfigOf(Field::Parse(text, file_label));
}

std::optional<bridge::VescRelease> ParseVescRelease(const std::string& text) {
  const std::optional<bridge::VescRelease> release = bridge::VescRelease::Parse(text);
  if (!release) return std::nullopt;
  try {
    (void)bridge::ValuesLayoutFor(release->major, release->minor);
  } catch (const bridge::VescUnsupportedFirmware&) {
    return std::nullopt;
  }
  return release;
}

double SurfaceSpeedForErpm(const CarHardware& hw, double erpm) {
  const double e = std::clamp(erpm, -hw.erpm_limit, hw.erpm_limit);
  const double wheel_rpm = e / hw.motor_pole_pairs / hw.gear_ratio;
  return wheel_rpm * 2.0 * std::numbers::pi / 60.0 * hw.wheel_radius;
}

double ErpmForSurfaceSpeed(const CarHardware& hw, double surface_speed) {
  const double wheel_rpm = surface_speed / hw.wheel_radius * 60.0 / (2.0 * std::numbers::pi);
  return wheel_rpm * hw.gear_ratio * hw.motor_pole_pairs;
}

double SteeringForServo(const CarHardware& hw, double servo) {
  const double delta = (std::clamp(servo, 0.0, 1.0) - hw.servo_center) * hw.servo_rad_per_unit;
  return std::clamp(delta, -hw.max_steering_angle, hw.max_steering_angle);
}

double TractiveForceLimit(const CarHardware& hw) {
  const double kt = 60.0 / (2.0 * std::numbers::pi * hw.motor_kv);  // N·m/A from rpm/V
  return hw.motor_current_max * kt * hw.gear_ratio / hw.wheel_radius;
}

}  // namespace ddp::twin
