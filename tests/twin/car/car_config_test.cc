#include "twin/car/car_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "tests/twin/mujoco_test_fixture.h"
#include "twin/io/yaml_fields.h"
#include "twin/world/world.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class CarConfigTest : public testing::MujocoTest {
 protected:
  static CarConfig Shipped() { return LoadCarConfig(ModelsDir() / "car.yaml"); }
};

TEST_F(CarConfigTest, ShippedCalibrationLoads) {
  const CarConfig c = Shipped();
  EXPECT_DOUBLE_EQ(c.calibration.speed_to_erpm_gain, 4614.0);
  EXPECT_DOUBLE_EQ(c.calibration.steering_angle_to_servo_offset, 0.5304);
  EXPECT_DOUBLE_EQ(c.actuation_latency_s, 0.1);
  EXPECT_EQ(c.hardware.motor_pole_pairs, 2);
  EXPECT_DOUBLE_EQ(c.geometry.footprint_length, 0.58);
  EXPECT_DOUBLE_EQ(c.geometry.world_scale, 0.1);
}

// the bridge's calibration must invert what the hardware does, or the car goes where the
// planner did not mean
TEST_F(CarConfigTest, CalibrationInvertsTheHardware) {
  const CarConfig c = Shipped();
  const CarCalibration& k = c.calibration;
  for (double v = 0.0; v <= 5.0; v += 0.25) {
    const double erpm = k.speed_to_erpm_gain * v + k.speed_to_erpm_offset;
    EXPECT_NEAR(SurfaceSpeedForErpm(c.hardware, erpm), v, 1e-4 * std::max(v, 1.0)) << v;
    EXPECT_NEAR(ErpmForSurfaceSpeed(c.hardware, SurfaceSpeedForErpm(c.hardware, erpm)), erpm, 1e-6);
  }
  for (double d = -k.max_steering_angle; d <= k.max_steering_angle; d += 0.05) {
    const double servo =
        std::clamp(k.steering_angle_to_servo_gain * d + k.steering_angle_to_servo_offset,
                   k.servo_min, k.servo_max);
    EXPECT_NEAR(SteeringForServo(c.hardware, servo), d, 1e-4) << d;
  }
  // the servo range reaches full lock both ways
  EXPECT_NEAR(SteeringForServo(c.hardware, k.servo_min), k.max_steering_angle, 1e-4);
  EXPECT_NEAR(SteeringForServo(c.hardware, k.servo_max), -k.max_steering_angle, 1e-4);
  EXPECT_DOUBLE_EQ(k.erpm_max, c.hardware.erpm_limit);
  EXPECT_DOUBLE_EQ(k.erpm_min, -c.hardware.erpm_limit);
}

TEST_F(CarConfigTest, HardwareLimitsClamp) {
  const CarHardware h = Shipped().hardware;
  EXPECT_DOUBLE_EQ(SurfaceSpeedForErpm(h, 1e6), SurfaceSpeedForErpm(h, h.erpm_limit));
  EXPECT_DOUBLE_EQ(SurfaceSpeedForErpm(h, -1e6), -SurfaceSpeedForErpm(h, h.erpm_limit));
  EXPECT_DOUBLE_EQ(SteeringForServo(h, 0.0), h.max_steering_angle);
  EXPECT_DOUBLE_EQ(SteeringForServo(h, 2.0), -h.max_steering_angle);
  EXPECT_DOUBLE_EQ(SteeringForServo(h, h.servo_center), 0.0);
}

// car.yaml and car.xml describe the same car
TEST_F(CarConfigTest, MatchesTheMujocoModel) {
  const CarConfig c = Shipped();
  const World w(ModelsDir(), ModelsDir() / "scenes" / "street.xml", {});
  const mjModel& m = w.model();
  auto id = [&m](mjtObj type, const char* name) {
    const int i = mj_name2id(&m, type, name);
    EXPECT_GE(i, 0) << name;
    return i;
  };
  EXPECT_NEAR(w.wheelbase(), c.calibration.wheelbase, 1e-9);
  const int tyre = id(mjOBJ_GEOM, "rl_tyre");
  EXPECT_NEAR(m.geom_size[3 * tyre], c.hardware.wheel_radius, 1e-9);
  const int drive = id(mjOBJ_ACTUATOR, "drive");
  EXPECT_NEAR(m.actuator_gear[6 * drive], c.hardware.wheel_radius, 1e-9);
  EXPECT_NEAR(m.actuator_ctrlrange[2 * drive + 1],
              SurfaceSpeedForErpm(c.hardware, c.hardware.erpm_limit), 1e-3);
  EXPECT_NEAR(m.actuator_forcerange[2 * drive + 1], TractiveForceLimit(c.hardware), 0.01);
  const int steer = id(mjOBJ_ACTUATOR, "steer");
  EXPECT_NEAR(m.actuator_ctrlrange[2 * steer + 1], c.hardware.max_steering_angle, 1e-9);
  EXPECT_NEAR(m.actuator_ctrlrange[2 * steer], -c.hardware.max_steering_angle, 1e-9);
  // servo slew rate = stall torque / damping of the steering joint
  const int joint = id(mjOBJ_JOINT, "steering");
  EXPECT_NEAR(m.actuator_forcerange[2 * steer + 1] / m.dof_damping[m.jnt_dofadr[joint]],
              c.hardware.steering_rate, 1e-9);
  const OrientedBox f = w.EgoFootprint();
  EXPECT_NEAR(f.length, c.geometry.footprint_length, 1e-9);
  EXPECT_NEAR(f.width, c.geometry.footprint_width, 1e-9);
  const int chassis = id(mjOBJ_GEOM, "chassis");
  EXPECT_NEAR(m.geom_pos[3 * chassis], c.geometry.rear_axle_to_centre, 1e-9);
  const int rl = id(mjOBJ_BODY, "rl_wheel"), rr = id(mjOBJ_BODY, "rr_wheel");
  EXPECT_NEAR(m.body_pos[3 * rl + 1] - m.body_pos[3 * rr + 1], c.geometry.track, 1e-9);
  EXPECT_NEAR(mj_getTotalmass(&m) - 0.0, 3.6 + 0.0, 0.5);  // the car dominates; agents none
}

// The shipped car.yaml's text.
std::string ShippedText() {
  std::ifstream in(ModelsDir() / "car.yaml");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The InputError of loading `text` as `file` ("" if it loads).
std::string LoadError(const fs::path& file, const std::string& text) {
  fs::create_directories(file.parent_path());
  std::ofstream(file) << text;
  std::string what;
  try {
    LoadCarConfig(file);
  } catch (const InputError& e) {
    what = e.what();
  }
  return what;
}

// The InputError of the shipped car.yaml with its first `from` (after `start`) replaced by `to`,
// loaded as `file`.
std::string EditedError(const fs::path& file, const std::string& from, const std::string& to,
                        size_t start = 0) {
  std::string text = ShippedText();
  const size_t at = text.find(from, start);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return LoadError(file, text);
}

TEST_F(CarConfigTest, ErrorsNameFileAndField) {
  auto error_with = [](const std::string& from, const std::string& to) {
    return EditedError(fs::path(::testing::TempDir()) / "ddplan_car_config" / "car.yaml", from, to);
  };
  EXPECT_THAT(error_with("  wheelbase: 0.3302", ""),
              HasSubstr("car.yaml: calibration.wheelbase: missing"));
  EXPECT_THAT(error_with("gear_ratio: 12.0794", "gear_ratio: twelve"),
              HasSubstr("hardware.gear_ratio: expected a finite number"));
  EXPECT_THAT(error_with("motor_pole_pairs: 2", "motor_pole_pairs: 2.5"),
              HasSubstr("hardware.motor_pole_pairs: expected a whole number"));
  EXPECT_THAT(error_with("servo_max: 0.8804", "servo_max: 0.1"),
              HasSubstr("calibration.servo_max: need 0 <= servo_min < servo_max <= 1"));
  EXPECT_THAT(error_with("track: 0.24", "trak: 0.24"),
              HasSubstr("geometry.trak: unknown key 'trak' (did you mean 'track'?)"));
  EXPECT_THAT(error_with("speed_to_erpm_gain: 4614.0", "speed_to_erpm_gain: 0"),
              HasSubstr("calibration.speed_to_erpm_gain: must have a magnitude in [100, 100000]"));
  // the latency: in [0, 0.5] s, finite, required
  const std::string latency = "actuation_latency_s: 0.1";
  for (const auto& [bad, why] : std::vector<std::pair<std::string, std::string>>{
           {"actuation_latency_s: -0.01", "must be in [0, 0.5] s"},
           {"actuation_latency_s: 0.6", "must be in [0, 0.5] s"},
           {"actuation_latency_s: .nan", "expected a finite number"},
           {"", "missing"}}) {
    EXPECT_THAT(error_with("  " + latency, bad.empty() ? bad : "  " + bad),
                HasSubstr("car.yaml: calibration.actuation_latency_s: " + why));
  }
}

// Issue #18: car.yaml was barely bounded (errors surfaced from deep in the run, naming neither
// the file nor the field; one message was a 300-digit number). Every field has a range, the
// message names the file as given and the field, and values print short.
TEST_F(CarConfigTest, EveryFieldIsBoundedAndTheMessageNamesFileAndField) {
  const fs::path file = fs::path(::testing::TempDir()) / "ddplan_car_config_ranges" / "my car.yaml";
  const std::string good = ShippedText();
  // `key: value` set to `key: to`; "block.key" is the key in that block, a bare key its first
  auto error_with = [&](const std::string& path, const std::string& to) {
    const size_t dot = path.find('.');
    const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
    const size_t block = dot == std::string::npos ? 0 : good.find("\n" + path.substr(0, dot) + ":");
    const size_t line = good.find("  " + key + ":", block);
    const std::string old = good.substr(line, good.find('\n', line) - line);
    return EditedError(file, old, "  " + key + ": " + to, block);
  };
  const std::string name = file.string() + ": ";
  struct Case {
    const char* block;
    const char* key;
    const char* bad;
    const char* why;
  };
  const Case cases[] = {
      {"calibration", "speed_to_erpm_gain", "1e300", "must have a magnitude in [100, 100000]"},
      {"calibration", "speed_to_erpm_offset", "-1e6", "must be in [-5000, 5000] ERPM"},
      {"calibration", "steering_angle_to_servo_gain", "0.01", "must have a magnitude in [0.1, 10]"},
      {"calibration", "steering_angle_to_servo_offset", "1.5", "must be in [0, 1]"},
      {"calibration", "servo_min", "-0.1", "must be in [0, 1]"},
      {"calibration", "erpm_limit", "1e7", "must be in [1000, 100000] ERPM"},
      {"calibration", "wheelbase", "30", "must be in [0.05, 2] m"},
      {"calibration", "max_steering_angle", "2", "must be in [0.01, 1.2] rad"},
      {"hardware", "motor_pole_pairs", "0", "must be a whole number in 1..100"},
      {"hardware", "gear_ratio", "1e-300", "must be in [1, 100]"},
      {"hardware", "wheel_radius", "2", "must be in [0.01, 0.5] m, got 2"},
      {"hardware", "erpm_limit", "500", "must be in [1000, 100000] ERPM"},
      {"hardware", "motor_kv", "1e9", "must be in [100, 10000] rpm per volt"},
      {"hardware", "motor_current_max", "0", "must be in [1, 300] A"},
      {"hardware", "servo_center", "7", "must be in [0, 1]"},
      {"hardware", "servo_rad_per_unit", "0", "must have a magnitude in [0.1, 10]"},
      {"hardware", "max_steering_angle", "-0.4", "must be in [0.01, 1.2] rad"},
      {"hardware", "steering_rate", "1e4", "must be in [0.1, 50] rad/s"},
      {"geometry", "footprint_length", "0", "must be in [0.05, 2] m"},
      {"geometry", "footprint_width", "9", "must be in [0.05, 2] m"},
      {"geometry", "rear_axle_to_centre", "-3", "must be in [-2, 2] m"},
      {"geometry", "track", "0.01", "must be in [0.05, 2] m"},
      {"geometry", "world_scale", "2", "must be in [0.001, 1]"},
  };
  for (const Case& c : cases) {
    const std::string err = error_with(std::string(c.block) + "." + c.key, c.bad);
    EXPECT_THAT(err, HasSubstr(name + c.block + "." + c.key + ": " + c.why)) << c.key;
    EXPECT_LT(err.size(), 200U) << err;
  }
  // a number of 300 digits prints as 1e+300, not as its digits
  EXPECT_THAT(error_with("wheel_radius", "1" + std::string(300, '0')),
              HasSubstr("hardware.wheel_radius: must be in [0.01, 0.5] m, got 1e+300"));
  // the cross-field checks the model needs; unknown keys are refused, even far from every
  // known one; duplicates as in scenarios. (key, new value, the message names)
  const std::tuple<const char*, const char*, std::string> more[] = {
      {"servo_min", "0.9", "calibration.servo_max: need 0 <= servo_min < servo_max <= 1"},
      {"steering_angle_to_servo_offset", "0.9",
       "calibration.steering_angle_to_servo_offset: must lie in [servo_min, servo_max]"},
      // the calibration's erpm_limit, found first
      {"erpm_limit", "30000", "calibration.erpm_limit: must be <= hardware.erpm_limit (23250)"},
      {"wheel_radius", "0.4", "hardware.erpm_limit: gives a top speed of 40.31"},
      {"rear_axle_to_centre", "0.5",
       "geometry.rear_axle_to_centre: puts the rear axle outside the footprint"},
      {"track", "0.4", "geometry.track: must be <= footprint_width (0.31 m), got 0.4"},
      {"track", "0.24\n  colour: red",
       name + "geometry.colour: unknown key 'colour' (expected one of"},
      {"track", "0.24\n  track: 0.25", name + "geometry.track: key 'track' given twice"},
      {"world_scale", "0.1\nnotes: x", name + "notes: unknown key 'notes'"},
  };
  for (const auto& [key, to, why] : more) EXPECT_THAT(error_with(key, to), HasSubstr(why)) << key;
  // and the shipped file passes
  EXPECT_EQ(error_with("track", "0.24"), "");
}

// hardware.firmware: the emulated VESC's release, optional, any of FW 3.60 to 7.00
TEST_F(CarConfigTest, FirmwareIsASupportedReleaseOrTheDefault) {
  EXPECT_EQ(Shipped().hardware.firmware, (bridge::VescRelease{6, 5}));
  const fs::path dir = fs::path(::testing::TempDir()) / "ddplan_car_config_firmware";
  fs::create_directories(dir);
  std::ifstream in(ModelsDir() / "car.yaml");
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string line = "  firmware: \"6.05\"";
  ASSERT_NE(good.find(line), std::string::npos);
  auto load_with = [&](const std::string& replacement) {
    std::string text = good;
    text.replace(text.find(line), line.size(), replacement);
    const fs::path file = dir / "car.yaml";
    std::ofstream(file) << text;
    return LoadCarConfig(file);
  };
  EXPECT_EQ(load_with("").hardware.firmware, kDefaultVescRelease);
  EXPECT_EQ(load_with("  firmware: \"5.02\"").hardware.firmware, (bridge::VescRelease{5, 2}));
  EXPECT_EQ(load_with("  firmware: 7.00").hardware.firmware, (bridge::VescRelease{7, 0}));
  for (const char* bad : {"\"7.01\"", "\"3.48\"", "\"6.5\"", "six"}) {
    try {
      load_with(std::string("  firmware: ") + bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("car.yaml: hardware.firmware: ")) << bad;
      EXPECT_THAT(e.what(), HasSubstr("3.60 to 7.00")) << bad;
    }
  }
  EXPECT_EQ(ParseVescRelease("6.06"), (bridge::VescRelease{6, 6}));
  EXPECT_FALSE(ParseVescRelease("7.01").has_value());
}

// The stand's other measurements (`twin calibrate`): optional (the shipped file has none),
// each read when given and bounded like every other field.
TEST_F(CarConfigTest, StandMeasurementsAreOptionalAndBounded) {
  const CarConfig shipped = Shipped();
  EXPECT_FALSE(shipped.actuation_latency_spread_s.has_value());
  EXPECT_FALSE(shipped.speed_loop_time_constant_s.has_value());
  EXPECT_FALSE(shipped.speed_loop_overshoot.has_value());
  const fs::path dir = fs::path(::testing::TempDir()) / "ddplan_car_config_stand";
  fs::create_directories(dir);
  std::ifstream in(ModelsDir() / "car.yaml");
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string line = "  actuation_latency_s: 0.1";
  const size_t at = good.find(line);
  ASSERT_NE(at, std::string::npos);
  auto load_with = [&](const std::string& extra) {
    std::string text = good;
    text.insert(good.find('\n', at) + 1, extra);
    const fs::path file = dir / "car.yaml";
    std::ofstream(file) << text;
    return LoadCarConfig(file);
  };
  const CarConfig c = load_with(
      "  actuation_latency_spread_s: 0.004\n  speed_loop_time_constant_s: 0.05\n"
      "  speed_loop_time_constant_spread_s: 0.002\n  speed_loop_overshoot: 0.1\n"
      "  speed_loop_overshoot_spread: 0.01\n");
  EXPECT_EQ(c.actuation_latency_spread_s, 0.004);
  EXPECT_EQ(c.speed_loop_time_constant_s, 0.05);
  EXPECT_EQ(c.speed_loop_time_constant_spread_s, 0.002);
  EXPECT_EQ(c.speed_loop_overshoot, 0.1);
  EXPECT_EQ(c.speed_loop_overshoot_spread, 0.01);
  EXPECT_DOUBLE_EQ(c.actuation_latency_s, 0.1);  // the latency itself as before
  for (const auto& [bad, why] : std::vector<std::pair<std::string, std::string>>{
           {"  speed_loop_time_constant_s: -0.01\n",
            "calibration.speed_loop_time_constant_s: must be in [0, 2] s"},
           {"  speed_loop_overshoot: 3\n", "calibration.speed_loop_overshoot: must be in [0, 2]"},
           {"  actuation_latency_spread_s: .inf\n",
            "calibration.actuation_latency_spread_s: expected a finite number"}}) {
    try {
      load_with(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("car.yaml: " + why)) << bad;
    }
  }
}


// geometry.world_scale: optional (a car.yaml from before the twin drew to scale is a 1/10
// car's), any scale in [0.001, 1] when given
TEST_F(CarConfigTest, WorldScaleIsOptionalAndDefaultsToATenthScaleCar) {
  const fs::path dir = fs::path(::testing::TempDir()) / "ddplan_car_config_scale";
  fs::create_directories(dir);
  std::ifstream in(ModelsDir() / "car.yaml");
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = good.find("  world_scale:");
  ASSERT_NE(at, std::string::npos);
  const size_t end = good.find('\n', at);
  auto load_with = [&](const std::string& replacement) {
    std::string text = good;
    text.replace(at, end - at, replacement);
    const fs::path file = dir / "car.yaml";
    std::ofstream(file) << text;
    return LoadCarConfig(file);
  };
  EXPECT_DOUBLE_EQ(load_with("").geometry.world_scale, 0.1);
  EXPECT_DOUBLE_EQ(load_with("  world_scale: 0.2").geometry.world_scale, 0.2);
}

}  // namespace
}  // namespace ddp::twin
