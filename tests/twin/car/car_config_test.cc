#include "twin/car/car_config.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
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

TEST_F(CarConfigTest, ErrorsNameFileAndField) {
  const fs::path dir = fs::path(::testing::TempDir()) / "ddplan_car_config";
  fs::create_directories(dir);
  std::ifstream in(ModelsDir() / "car.yaml");
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto error_with = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const fs::path file = dir / "car.yaml";
    std::ofstream(file) << text;
    try {
      LoadCarConfig(file);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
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
              HasSubstr("calibration.speed_to_erpm_gain: must not be 0"));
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

}  // namespace
}  // namespace ddp::twin
