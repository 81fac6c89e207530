#include "twin/calibrate/calibration_block.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "twin/io/model_paths.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

bridge::StepResponseSummary Measured() {
  bridge::StepResponseSummary s;
  s.steps = 7;
  s.latency_s = {0.0809, 0.00057, 0.0795, 0.081};
  s.time_constant_s = {0.0501, 0.0002, 0.0497, 0.0502};
  s.overshoot = {0.012, 0.003, 0.01, 0.02};
  return s;
}

// The block pasted over car.yaml's own loads, with the car's mapping unchanged and the
// stand's measurements read back.
TEST(CalibrationBlockTest, PastedOverCarYamlsBlockItLoadsWithTheMeasurements) {
  const fs::path models = ModelsDir();
  const CarConfig car = LoadCarConfig(models / "car.yaml");
  const std::string block = CalibrationBlock(car, Measured(), "measured on the stand");
  EXPECT_EQ(block.rfind("# measured on the stand\ncalibration:\n", 0), 0U) << block;
  EXPECT_THAT(block, HasSubstr("  speed_to_erpm_gain: 4614\n"));
  EXPECT_THAT(block, HasSubstr("  steering_angle_to_servo_gain: -0.8355\n"));
  EXPECT_THAT(block, HasSubstr("  actuation_latency_s: 0.0809\n"));
  EXPECT_THAT(block, HasSubstr("  speed_loop_time_constant_s: 0.0501\n"));

  std::ifstream in(models / "car.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t from = text.find("calibration:\n");
  const size_t to = text.find("\nhardware:");
  ASSERT_NE(from, std::string::npos);
  ASSERT_NE(to, std::string::npos);
  text.replace(from, to - from, block);
  const fs::path dir = fs::path(::testing::TempDir()) / "ddplan_calibration_block";
  fs::create_directories(dir);
  std::ofstream(dir / "car.yaml") << text;
  const CarConfig back = LoadCarConfig(dir / "car.yaml");
  EXPECT_EQ(back.calibration.speed_to_erpm_gain, car.calibration.speed_to_erpm_gain);
  EXPECT_EQ(back.calibration.steering_angle_to_servo_gain,
            car.calibration.steering_angle_to_servo_gain);
  EXPECT_EQ(back.calibration.steering_angle_to_servo_offset,
            car.calibration.steering_angle_to_servo_offset);
  EXPECT_EQ(back.calibration.servo_min, car.calibration.servo_min);
  EXPECT_EQ(back.calibration.servo_max, car.calibration.servo_max);
  EXPECT_EQ(back.calibration.erpm_max, car.calibration.erpm_max);
  EXPECT_EQ(back.calibration.wheelbase, car.calibration.wheelbase);
  EXPECT_EQ(back.calibration.max_steering_angle, car.calibration.max_steering_angle);
  EXPECT_DOUBLE_EQ(back.actuation_latency_s, 0.0809);
  EXPECT_EQ(back.actuation_latency_spread_s, 0.00057);
  EXPECT_EQ(back.speed_loop_time_constant_s, 0.0501);
  EXPECT_EQ(back.speed_loop_time_constant_spread_s, 0.0002);
  EXPECT_EQ(back.speed_loop_overshoot, 0.012);
  EXPECT_EQ(back.speed_loop_overshoot_spread, 0.003);
}

// A measurement car.yaml could not hold is refused, never written into a file that fails.
TEST(CalibrationBlockTest, AMeasurementOutsideCarYamlsRangeIsRefused) {
  const CarConfig car = LoadCarConfig(ModelsDir() / "car.yaml");
  bridge::StepResponseSummary slow = Measured();
  slow.latency_s.mean = 0.7;
  try {
    (void)CalibrationBlock(car, slow, "x");
    ADD_FAILURE() << "a 0.7 s latency was written";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("actuation_latency_s 0.7"));
  }
}

}  // namespace
}  // namespace ddp::twin
