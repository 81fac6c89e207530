#include "twin/car/vesc_emulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "bridge/transport/memory_pipe.h"
#include "bridge/vesc/vesc_commands.h"
#include "bridge/vesc/vesc_decoder.h"
#include "bridge/vesc/vesc_values.h"
#include "tests/twin/mujoco_test_fixture.h"

namespace ddp::twin {
namespace {

// The car's end of the pipe, written by hand: frames out, GET_VALUES replies back.
class VescEmulatorTest : public testing::MujocoTest {
 protected:
  VescEmulatorTest() : world_(Models(), Scene("street"), {}) {}

  void Send(const bridge::VescCommand& c) {
    ASSERT_TRUE(pipe_.a().Write(bridge::EncodeCommandFrame(c)));
  }
  // Runs the world for `seconds` with the emulator before every step.
  void Simulate(VescEmulator& vesc, double seconds) {
    const int steps = static_cast<int>(std::lround(seconds / world_.timestep()));
    for (int k = 0; k < steps; ++k) {
      vesc.Apply(world_.time());
      world_.Step(1);
    }
  }
  // 50 Hz: the drive command and the servo, as the car's link sends them
  void Drive(VescEmulator& vesc, const bridge::VescCommand& motor, double servo, double seconds) {
    for (int i = 0; i < static_cast<int>(std::lround(seconds / 0.02)); ++i) {
      Send(motor);
      Send(bridge::VescSetServoPos{servo});
      Simulate(vesc, 0.02);
    }
  }
  // The last GET_VALUES reply the emulator wrote.
  std::optional<bridge::VescValues> LastValues() {
    std::vector<std::uint8_t> bytes;
    pipe_.a().Read(bytes);
    std::optional<bridge::VescValues> v;
    decoder_.Feed(bytes, world_.time(), [&v](std::span<const std::uint8_t> p) {
      if (!p.empty() && p[0] == 4) v = bridge::DecodeValuesReply(p);
    });
    return v;
  }

  CarConfig car_ = LoadCarConfig(Models() / "car.yaml");
  World world_;
  bridge::MemoryPipe pipe_;
  bridge::VescDecoder decoder_;
};

TEST_F(VescEmulatorTest, SetRpmDrivesTheSpeedLoopAndGetValuesReportsTheMotor) {
  world_.Reset({0.0, -0.3, 0.0}, 0.0);
  VescEmulator vesc(car_, pipe_.b(), world_);
  const double erpm = ErpmForSurfaceSpeed(car_.hardware, 1.5);
  Drive(vesc, bridge::VescSetRpm{static_cast<std::int32_t>(std::lround(erpm))},
        car_.hardware.servo_center, 2.0);
  EXPECT_NEAR(world_.Ego().wheel_speed, 1.5, 0.05);
  EXPECT_FALSE(vesc.timed_out());
  Send(bridge::VescGetValuesRequest{});
  Simulate(vesc, 0.002);
  const std::optional<bridge::VescValues> v = LastValues();
  ASSERT_TRUE(v);
  EXPECT_NEAR(v->erpm, erpm, 0.05 * erpm);
  EXPECT_NEAR(v->input_voltage, 11.1, 0.05);
  // six counts per electrical revolution over the 2 s (the car accelerated from rest)
  EXPECT_GT(v->tachometer, 0);
  EXPECT_LT(v->tachometer, erpm / 60.0 * 6.0 * 2.0);
  EXPECT_GT(v->duty, 0.0);
}

TEST_F(VescEmulatorTest, CurrentBrakeStopsTheCarAndTheServoSteers) {
  world_.Reset({0.0, -0.3, 0.0}, 1.5);
  VescEmulator vesc(car_, pipe_.b(), world_);
  const double servo = car_.hardware.servo_center + 0.1;
  Drive(vesc, bridge::VescSetCurrentBrake{20.0}, servo, 1.5);
  EXPECT_LT(std::abs(world_.Ego().speed), 0.05);
  EXPECT_NEAR(world_.Ego().steering, SteeringForServo(car_.hardware, servo), 0.01);
}

TEST_F(VescEmulatorTest, TheFirmwareTimeoutCoastsByDefaultAndBrakesWhenConfigured) {
  for (const double brake : {0.0, 20.0}) {
    world_.Reset({0.0, -0.3, 0.0}, 1.5);
    bridge::MemoryPipe pipe;
    VescEmulatorOptions o;
    o.command_timeout = 0.5;
    o.timeout_brake_current = brake;
    o.actuation_latency = 0.0;  // the release acts at once
    VescEmulator vesc(car_, pipe.b(), world_, o);
    const std::int32_t erpm =
        static_cast<std::int32_t>(std::lround(ErpmForSurfaceSpeed(car_.hardware, 1.5)));
    ASSERT_TRUE(pipe.a().Write(bridge::EncodeCommandFrame(bridge::VescSetRpm{erpm})));
    Simulate(vesc, 0.4);
    EXPECT_FALSE(vesc.timed_out());
    Simulate(vesc, 0.2);  // 0.6 s without a command
    EXPECT_TRUE(vesc.timed_out());
    EXPECT_NEAR(world_.drive_force(), 0.0, brake == 0.0 ? 1e-9 : 1e9);  // released: no force
    Simulate(vesc, 1.5);
    if (brake == 0.0) {
      EXPECT_GT(world_.Ego().speed, 0.5) << "a released motor coasts";
    } else {
      EXPECT_LT(std::abs(world_.Ego().speed), 0.05) << "the timeout brake current stops it";
    }
  }
}

TEST_F(VescEmulatorTest, ActuationLatencyDelaysTheCommand) {
  world_.Reset({0.0, -0.3, 0.0}, 0.0);
  VescEmulatorOptions o;
  o.actuation_latency = 0.1;
  VescEmulator vesc(car_, pipe_.b(), world_, o);
  const std::int32_t erpm =
      static_cast<std::int32_t>(std::lround(ErpmForSurfaceSpeed(car_.hardware, 1.0)));
  Send(bridge::VescSetRpm{erpm});
  Simulate(vesc, 0.08);
  EXPECT_LT(world_.Ego().wheel_speed, 0.01);  // not yet
  Simulate(vesc, 0.3);
  EXPECT_GT(world_.Ego().wheel_speed, 0.5);
}

TEST_F(VescEmulatorTest, TheLatencyDefaultsToTheCarsCalibration) {
  EXPECT_DOUBLE_EQ(VescEmulator(car_, pipe_.b(), world_).actuation_latency(),
                   car_.actuation_latency_s);
  VescEmulatorOptions o;
  o.actuation_latency = 0.0;
  EXPECT_DOUBLE_EQ(VescEmulator(car_, pipe_.b(), world_, o).actuation_latency(), 0.0);
  o.actuation_latency = -0.1;
  EXPECT_THROW(VescEmulator(car_, pipe_.b(), world_, o), std::invalid_argument);
  o.actuation_latency = std::numeric_limits<double>::infinity();
  EXPECT_THROW(VescEmulator(car_, pipe_.b(), world_, o), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::twin
