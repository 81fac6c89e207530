#include "twin/car/car_config.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "twin/io/yaml_fields.h"

namespace ddp::twin {
namespace {

double Positive(const Field& f) {
  const double v = f.Number();
  if (!(v > 0.0)) f.Fail("must be > 0");
  return v;
}

double NonZero(const Field& f) {
  const double v = f.Number();
  if (v == 0.0) f.Fail("must not be 0");
  return v;
}

}  // namespace

CarConfig LoadCarConfig(const std::filesystem::path& file) {
  const Field root = Field::Load(file);
  root.CheckKeys({"calibration", "hardware", "geometry"});
  CarConfig c;

  const Field cal = root.Get("calibration");
  cal.CheckKeys({"speed_to_erpm_gain", "speed_to_erpm_offset", "steering_angle_to_servo_gain",
                 "steering_angle_to_servo_offset", "servo_min", "servo_max", "erpm_limit",
                 "wheelbase", "max_steering_angle", "actuation_latency_s"});
  CarCalibration& k = c.calibration;
  k.speed_to_erpm_gain = NonZero(cal.Get("speed_to_erpm_gain"));
  k.speed_to_erpm_offset = cal.Get("speed_to_erpm_offset").Number();
  k.steering_angle_to_servo_gain = NonZero(cal.Get("steering_angle_to_servo_gain"));
  k.steering_angle_to_servo_offset = cal.Get("steering_angle_to_servo_offset").Number();
  k.servo_min = cal.Get("servo_min").Number();
  k.servo_max = cal.Get("servo_max").Number();
  if (!(0.0 <= k.servo_min && k.servo_min < k.servo_max && k.servo_max <= 1.0)) {
    cal.Get("servo_max").Fail("need 0 <= servo_min < servo_max <= 1");
  }
  const double erpm_limit = Positive(cal.Get("erpm_limit"));
  k.erpm_min = -erpm_limit;
  k.erpm_max = erpm_limit;
  k.wheelbase = Positive(cal.Get("wheelbase"));
  k.max_steering_angle = Positive(cal.Get("max_steering_angle"));
  // beyond half a second a 10 Hz planner's commands would act five cycles late: a car that
  // slow needs its controller fixed, not compensated
  const Field latency = cal.Get("actuation_latency_s");
  c.actuation_latency_s = latency.Number();
  if (!(c.actuation_latency_s >= 0.0 && c.actuation_latency_s <= 0.5)) {
    latency.Fail("must be in [0, 0.5] s");
  }

  const Field hw = root.Get("hardware");
  hw.CheckKeys({"motor_pole_pairs", "gear_ratio", "wheel_radius", "erpm_limit", "motor_kv",
                "motor_current_max", "servo_center", "servo_rad_per_unit", "max_steering_angle",
                "steering_rate"});
  CarHardware& h = c.hardware;
  const Field pole_pairs = hw.Get("motor_pole_pairs");
  const std::int64_t pp = pole_pairs.Integer();
  if (pp < 1 || pp > 100) pole_pairs.Fail("must be a whole number in 1..100");
  h.motor_pole_pairs = static_cast<int>(pp);
  h.gear_ratio = Positive(hw.Get("gear_ratio"));
  h.wheel_radius = Positive(hw.Get("wheel_radius"));
  h.erpm_limit = Positive(hw.Get("erpm_limit"));
  h.motor_kv = Positive(hw.Get("motor_kv"));
  h.motor_current_max = Positive(hw.Get("motor_current_max"));
  h.servo_center = hw.Get("servo_center").Number();
  h.servo_rad_per_unit = NonZero(hw.Get("servo_rad_per_unit"));
  h.max_steering_angle = Positive(hw.Get("max_steering_angle"));
  h.steering_rate = Positive(hw.Get("steering_rate"));

  const Field geo = root.Get("geometry");
  geo.CheckKeys({"footprint_length", "footprint_width", "rear_axle_to_centre", "track"});
  CarGeometry& g = c.geometry;
  g.footprint_length = Positive(geo.Get("footprint_length"));
  g.footprint_width = Positive(geo.Get("footprint_width"));
  g.rear_axle_to_centre = geo.Get("rear_axle_to_centre").Number();
  g.track = Positive(geo.Get("track"));
  return c;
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
