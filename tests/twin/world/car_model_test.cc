// Physics of models/car.xml against the documented model (models/README.md, "Measured"):
// top speed, braking distance, turning radius, steering slew rate and the timestep study.
// Every expected value is derived here from the model's parameters, not copied from a run.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "tests/twin/mujoco_test_fixture.h"
#include "twin/world/world.h"

namespace ddp::twin {
namespace {

// parameters of models/car.xml (models/README.md table)
constexpr double kMass = 3.6;               // kg, whole car
constexpr double kWheelInertia = 1.25e-4;   // kg·m² about the axle, each of four
constexpr double kRadius = 0.05;            // m
constexpr double kForceLimit = 23.07;       // N, drive actuator forcerange
constexpr double kKv = 75.0;                // N/(m/s), drive actuator gain
constexpr double kTopSurfaceSpeed = 5.039;  // m/s, drive ctrlrange = ERPM limit / gain
constexpr double kWheelbase = 0.3302;       // m
constexpr double kMaxSteer = 0.4189;        // rad
constexpr double kSteerRate = 3.2;          // rad/s = stall torque / damping
constexpr double kMu = 1.05;
constexpr double kG = 9.81;

class CarModelTest : public testing::MujocoTest {
 protected:
  World MakeWorld(double timestep = 0.0) {
    WorldOptions options;
    if (timestep > 0.0) options.timestep = timestep;
    return World(Models(), Scene("street"), {}, options);
  }
};

int Steps(const World& w, double seconds) {
  return static_cast<int>(std::lround(seconds / w.timestep()));
}

// Braking from v0 at the force limit: the speed loop saturates while kv·v > F, then decays
// exponentially with τ = M/kv; M includes the wheels' rotational inertia.
double ModelBrakingDistance(double v0) {
  const double m_eff = kMass + 4.0 * kWheelInertia / (kRadius * kRadius);
  const double a = kForceLimit / m_eff;
  const double v1 = kForceLimit / kKv;
  return (v0 * v0 - v1 * v1) / (2.0 * a) + v1 * m_eff / kKv;
}

// Distance the car rolls from speed v0 with the speed target at 0 (the brake of the speed loop)
double MeasureBrakingDistance(World& w, double v0) {
  w.Reset({0.0, -0.3, 0.0}, v0);
  w.SetDrive(0.0, w.drive_force_limit());  // the speed loop brakes toward 0
  const double x0 = w.Ego().pose.x;
  for (int k = 0; k < Steps(w, 2.0) && w.Ego().speed > 1e-3; ++k) w.Step(1);
  return w.Ego().pose.x - x0;
}

TEST_F(CarModelTest, TopSpeedIsTheErpmLimitLessTheRollingRadiusLoss) {
  World w = MakeWorld();
  w.Reset({-20.0, -0.3, 0.0}, 0.0);
  w.SetDrive(100.0, w.drive_force_limit());  // clamped to the ERPM limit's surface speed
  w.Step(Steps(w, 2.5));
  const EgoTruth e = w.Ego();
  // the loop holds ω·r at the limit; the car moves at ω·r_eff (tyre compression)
  const double expected = kTopSurfaceSpeed * w.rolling_radius() / kRadius;
  std::printf("top speed: %.4f m/s (model %.4f, surface %.4f)\n", e.speed, expected, e.wheel_speed);
  EXPECT_NEAR(e.wheel_speed, kTopSurfaceSpeed, 0.002 * kTopSurfaceSpeed);
  EXPECT_NEAR(e.speed, expected, 0.002 * expected);
  EXPECT_NEAR(e.speed, kTopSurfaceSpeed, 0.01 * kTopSurfaceSpeed);
  EXPECT_NEAR(e.pose.y, -0.3, 1e-3);  // straight
}

TEST_F(CarModelTest, AccelerationIsForceLimited) {
  World w = MakeWorld();
  w.Reset({0.0, -0.3, 0.0}, 0.0);
  w.SetDrive(3.0, w.drive_force_limit());
  w.Step(Steps(w, 0.2));  // saturated all along: 0.2 s · 6.07 m/s² ≈ 1.2 m/s < 3 − F/kv
  const double m_eff = kMass + 4.0 * kWheelInertia / (kRadius * kRadius);
  const double expected = kForceLimit / m_eff * 0.2;
  std::printf("speed after 0.2 s at full drive: %.4f m/s (model %.4f)\n", w.Ego().speed, expected);
  EXPECT_NEAR(w.Ego().speed, expected, 0.03 * expected);
}

TEST_F(CarModelTest, BrakingDistanceFromTwoMetresPerSecondMatchesTheModel) {
  World w = MakeWorld();
  const double d = MeasureBrakingDistance(w, 2.0);
  const double expected = ModelBrakingDistance(2.0);
  std::printf("braking distance from 2 m/s: %.4f m (model %.4f)\n", d, expected);
  EXPECT_NEAR(d, expected, 0.02 * expected);
  // torque-limited, not friction-limited: the tyres could give μg
  EXPECT_GT(kMu * kG, kForceLimit / kMass * 1.5);
  EXPECT_NEAR(w.Ego().pose.y, -0.3, 1e-3);
}

TEST_F(CarModelTest, BrakingDistanceConvergesWithTimestep) {
  const double dts[] = {0.002, 0.001, 0.0005, 0.00025};
  double d[4];
  for (int i = 0; i < 4; ++i) {
    World w = MakeWorld(dts[i]);
    d[i] = MeasureBrakingDistance(w, 2.0);
    std::printf("dt %.5f s: braking distance %.5f m\n", dts[i], d[i]);
  }
  // semi-implicit Euler is first order: the error halves with the step
  EXPECT_NEAR(d[1], d[3], 0.0015);  // the chosen 1 ms is within 1.5 mm of 0.25 ms
  EXPECT_LT(std::abs(d[2] - d[3]), std::abs(d[0] - d[3]));
}

TEST_F(CarModelTest, TurningRadiusAtFullLockIsKinematic) {
  World w = MakeWorld();
  w.Reset({0.0, -0.3, 0.0}, 0.0);
  w.SetDrive(1.0, w.drive_force_limit());
  w.SetSteering(1.0);  // clamped to the servo range 0.4189
  w.Step(Steps(w, 3.0));
  const EgoTruth e = w.Ego();
  const double radius = e.speed / e.yaw_rate;
  const double expected = kWheelbase / std::tan(kMaxSteer);
  std::printf("turning radius at full lock, 1 m/s: %.4f m (kinematic %.4f)\n", radius, expected);
  EXPECT_NEAR(e.steering, kMaxSteer, 1e-3);
  EXPECT_NEAR(radius, expected, 0.02 * expected);
  EXPECT_LT(std::abs(e.lateral_speed / e.speed), 0.03);  // rear tyres barely slip
}

TEST_F(CarModelTest, TurnsRightAsMirrorOfLeft) {
  World w = MakeWorld();
  w.Reset({0.0, 0.0, 0.0}, 1.0);
  w.SetSteering(-0.2);  // rolling at 1 m/s since Reset
  w.Step(Steps(w, 2.0));
  const EgoTruth e = w.Ego();
  EXPECT_LT(e.yaw_rate, 0.0);
  EXPECT_NEAR(e.speed / e.yaw_rate, -kWheelbase / std::tan(0.2), 0.02 * kWheelbase / 0.2);
}

TEST_F(CarModelTest, SteeringSlewsAtTheServoRate) {
  World w = MakeWorld();
  w.Reset({0.0, -0.3, 0.0}, 0.0);
  w.SetSteering(kMaxSteer);
  double t_lo = -1.0, t_hi = -1.0;
  for (int k = 0; k < Steps(w, 0.5); ++k) {
    w.Step(1);
    const double s = w.Ego().steering;
    if (t_lo < 0.0 && s >= 0.1) t_lo = w.time();
    if (t_hi < 0.0 && s >= 0.3) t_hi = w.time();
  }
  ASSERT_GT(t_hi, t_lo);
  const double rate = 0.2 / (t_hi - t_lo);
  std::printf("steering slew rate: %.3f rad/s (servo %.1f)\n", rate, kSteerRate);
  EXPECT_NEAR(rate, kSteerRate, 0.05 * kSteerRate);
  EXPECT_NEAR(w.Ego().steering, kMaxSteer, 1e-3);
}

TEST_F(CarModelTest, HardManoeuvresRaiseNoWarnings) {
  // top speed into full lock: the car slides (μg < v²/R) but the simulation stays sound
  World w = MakeWorld();
  w.Reset({0.0, -0.3, 0.0}, 5.0);
  w.SetSteering(kMaxSteer);  // rolling at 5 m/s since Reset
  w.Step(Steps(w, 1.0));
  w.SetDrive(0.0, w.drive_force_limit());
  w.SetSteering(-kMaxSteer);
  w.Step(Steps(w, 1.0));
  const EgoTruth e = w.Ego();
  EXPECT_TRUE(std::isfinite(e.pose.x) && std::isfinite(e.speed));
  EXPECT_LT(std::abs(e.speed), 1.0);
}

}  // namespace
}  // namespace ddp::twin
