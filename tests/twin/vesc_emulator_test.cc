#include "twin/vesc_emulator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "mujoco_test_fixture.h"

namespace ddp::twin {
namespace {

class VescEmulatorTest : public testing::MujocoTest {
 protected:
  CarConfig car_ = LoadCarConfig(Models() / "car.yaml");
};

// Runs the world for `seconds`, applying the emulator before every step.
void Simulate(World& w, VescEmulator& vesc, double seconds) {
  const int steps = static_cast<int>(std::lround(seconds / w.timestep()));
  for (int k = 0; k < steps; ++k) {
    vesc.Apply(w.time());
    w.Step(1);
  }
}

TEST_F(VescEmulatorTest, DrivesTheSpeedLoopToTheCommandedErpm) {
  World w(Models(), Scene("street"), {});
  w.Reset({0.0, -0.3, 0.0}, 0.0);
  bridge::InProcessLink link;
  VescEmulator vesc(car_.hardware, link, w);
  const double erpm = ErpmForSurfaceSpeed(car_.hardware, 1.5);
  for (int i = 0; i < 100; ++i) {  // 2 s of 50 Hz commands
    link.SendTargets({erpm, car_.hardware.servo_center});
    Simulate(w, vesc, 0.02);
  }
  EXPECT_NEAR(w.Ego().wheel_speed, 1.5, 0.05);
  EXPECT_FALSE(vesc.timed_out());
  vesc.Publish(w.time());
  const std::optional<bridge::MotorTelemetry> t = link.PollTelemetry();
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->erpm, erpm, 0.05 * erpm);
  EXPECT_DOUBLE_EQ(t->servo, car_.hardware.servo_center);
  EXPECT_DOUBLE_EQ(t->stamp, w.time());
  // six counts per electrical revolution over the 2 s (the car accelerated from rest)
  EXPECT_GT(t->tachometer, 0);
  EXPECT_LT(t->tachometer, erpm / 60.0 * 6.0 * 2.0);
}

TEST_F(VescEmulatorTest, StopsTheMotorAfterTheCommandTimeout) {
  World w(Models(), Scene("street"), {});
  w.Reset({0.0, -0.3, 0.0}, 1.5);
  bridge::InProcessLink link;
  VescEmulator vesc(car_.hardware, link, w, 0.5);
  link.SendTargets({ErpmForSurfaceSpeed(car_.hardware, 1.5), car_.hardware.servo_center});
  Simulate(w, vesc, 0.4);
  EXPECT_FALSE(vesc.timed_out());
  EXPECT_GT(w.Ego().speed, 1.3);
  Simulate(w, vesc, 2.0);  // no command for 2 s
  EXPECT_TRUE(vesc.timed_out());
  EXPECT_LT(std::abs(w.Ego().speed), 0.05);
  // a fresh command clears the timeout
  link.SendTargets({ErpmForSurfaceSpeed(car_.hardware, 1.0), car_.hardware.servo_center});
  Simulate(w, vesc, 0.02);
  EXPECT_FALSE(vesc.timed_out());
}

TEST_F(VescEmulatorTest, TheServoPositionSteersThroughTheLinkage) {
  World w(Models(), Scene("street"), {});
  w.Reset({0.0, -0.3, 0.0}, 1.0);
  bridge::InProcessLink link;
  VescEmulator vesc(car_.hardware, link, w);
  const double servo = car_.hardware.servo_center + 0.1;
  for (int i = 0; i < 25; ++i) {
    link.SendTargets({ErpmForSurfaceSpeed(car_.hardware, 1.0), servo});
    Simulate(w, vesc, 0.02);
  }
  EXPECT_NEAR(w.Ego().steering, SteeringForServo(car_.hardware, servo), 0.01);
}

}  // namespace
}  // namespace ddp::twin
