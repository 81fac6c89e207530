#include "twin/calibrate/calibration_run.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bridge/core/step_response.h"
#include "bridge/vesc/vesc_firmware_model.h"
#include "bridge/vesc/vesc_fw_version.h"
#include "tests/twin/mujoco_test_fixture.h"
#include "tests/twin/silent_vesc.h"

namespace ddp::twin {
namespace {

// The speed loop's small-signal lag of models/car.xml: its drive's effective mass over kv
// (3.8 kg / 75 N/(m/s), models/README.md).
constexpr double kModelLag = 0.05;

const bridge::VescMotorCommand kBrake{bridge::VescControlMode::kCurrentBrake, 20.0};

class CalibrationRunTest : public testing::MujocoTest {
 protected:
  CalibrationOptions Options(const char* bridge, double latency) const {
    CalibrationOptions o;
    o.bridge = BridgeSpec::Parse(bridge);
    o.vesc.actuation_latency = latency;
    // what the emulator holds once the drive has ended, whichever way
    o.on_end = [this](CarLink& link) {
      if (link.emulator() != nullptr) ended_with_ = link.emulator()->firmware().command();
    };
    return o;
  }
  CarConfig car_ = LoadCarConfig(Models() / "car.yaml");
  mutable std::optional<bridge::VescMotorCommand> ended_with_;
};

// The check: over the pty (the car's serial code path) against the emulator set to
// 0.08 s, every step recovers the latency and the model's lag within 10 %, and the car is
// braked at the end.
TEST_F(CalibrationRunTest, RecoversTheEmulatorsLatencyAndTheModelsLagOverAPty) {
  const CalibrationResult r = RunCalibration(car_, Models(), Options("pty", 0.08));
  EXPECT_FALSE(r.ended_early.has_value()) << *r.ended_early;
  ASSERT_EQ(r.responses.size(), 7U);  // [0.5, 0.75] four times: seven steps after the launch
  std::vector<bridge::StepResponse> fits;
  for (const auto& f : r.responses) {
    ASSERT_TRUE(f.has_value());
    fits.push_back(*f);
    std::printf("latency %.4f s  tau %.4f s  overshoot %.4f  %.3f -> %.3f m/s\n", f->latency_s,
                f->time_constant_s, f->overshoot, f->initial, f->final_speed);
    EXPECT_NEAR(f->latency_s, 0.08, 0.008);
    EXPECT_NEAR(f->time_constant_s, kModelLag, 0.1 * kModelLag);
  }
  const bridge::StepResponseSummary s = bridge::Summarise(fits);
  EXPECT_NEAR(s.latency_s.mean, 0.08, 0.008);
  EXPECT_NEAR(s.time_constant_s.mean, kModelLag, 0.1 * kModelLag);
  EXPECT_EQ(ended_with_, kBrake);
  EXPECT_FALSE(r.firmware.empty());
}

// Another latency and an old firmware (5.02, the 73-byte GET_VALUES) in memory: the same
// recovery, so nothing in the estimate is tuned to 0.08 s or to one layout.
TEST_F(CalibrationRunTest, RecoversAnotherLatencyWithAnOldFirmware) {
  CalibrationOptions o = Options("memory", 0.15);
  o.vesc.release = bridge::VescRelease{5, 2};
  o.plan.repeats = 2;
  const CalibrationResult r = RunCalibration(car_, Models(), o);
  ASSERT_EQ(r.responses.size(), 3U);
  for (const auto& f : r.responses) {
    ASSERT_TRUE(f.has_value());
    EXPECT_NEAR(f->latency_s, 0.15, 0.015);
    EXPECT_NEAR(f->time_constant_s, kModelLag, 0.1 * kModelLag);
  }
  EXPECT_EQ(r.firmware.rfind("5.02", 0), 0U) << r.firmware;
}

// A stop signal mid-drive: the drive ends at that tick, braked, with only the steps that
// were complete.
TEST_F(CalibrationRunTest, AStopEndsTheDriveBraked) {
  CalibrationOptions o = Options("memory", 0.08);
  double now = 0.0;
  o.on_tick = [&now](CarLink&, double t) { now = t; };
  o.stop = [&now]() -> std::optional<std::string> {
    if (now >= 3.5) return "stopped by SIGINT";  // launch 2 s, then 1.5 holds
    return std::nullopt;
  };
  const CalibrationResult r = RunCalibration(car_, Models(), o);
  EXPECT_EQ(r.ended_early, "stopped by SIGINT");
  EXPECT_EQ(r.steps.size(), 1U);
  EXPECT_EQ(ended_with_, kBrake);
}

// An error mid-drive (here thrown by the hook): the car is braked before it goes on.
TEST_F(CalibrationRunTest, AnErrorBrakesTheCarBeforeItGoesOn) {
  CalibrationOptions o = Options("pty", 0.08);
  o.on_tick = [](CarLink&, double t) {
    if (t >= 2.5) throw std::runtime_error("a disk full");
  };
  EXPECT_THROW(RunCalibration(car_, Models(), o), std::runtime_error);
  EXPECT_EQ(ended_with_, kBrake);
}

// The controller's kill switch (a FW 5.03+ reply reports it) ends the drive like a lost link.
TEST_F(CalibrationRunTest, TheControllersKillSwitchEndsTheDrive) {
  CalibrationOptions o = Options("memory", 0.08);
  o.on_tick = [](CarLink& link, double t) {
    if (t >= 2.5) link.emulator()->SetKillSwitch(true);
  };
  const CalibrationResult r = RunCalibration(car_, Models(), o);
  ASSERT_TRUE(r.ended_early.has_value());
  EXPECT_EQ(r.controller_stop, bridge::ControllerStop::kKillSwitch);
  EXPECT_TRUE(r.steps.empty());
}

// The real car's path (serial, paced by the wall clock): a VESC on the far end of a pty that
// answers for 1.5 s and then goes silent. The drive ends within the link's deadline and the
// controller received SET_CURRENT_BRAKE after the silence began.
TEST_F(CalibrationRunTest, ALostLinkOnASerialDeviceBrakes) {
  testing::SilentVesc vesc(1.5, 2307);  // 0.5 m/s
  CalibrationOptions o;
  o.bridge = BridgeSpec::Parse(vesc.bridge());
  const CalibrationResult r = RunCalibration(car_, Models(), o);
  const double ended = vesc.Seconds();
  vesc.Stop();
  ASSERT_TRUE(r.ended_early.has_value());
  EXPECT_EQ(r.controller_stop, bridge::ControllerStop::kNone);
  ASSERT_GT(vesc.silent_at(), 0.0);
  EXPECT_LT(ended - vesc.silent_at(), 1.0) << *r.ended_early;
  EXPECT_GE(vesc.brake_at(), vesc.silent_at()) << "no SET_CURRENT_BRAKE after the silence";
  EXPECT_TRUE(r.steps.empty());  // it went silent during the launch
}

}  // namespace
}  // namespace ddp::twin
