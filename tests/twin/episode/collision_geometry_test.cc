#include "twin/episode/collision_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ddp::twin {
namespace {

MovingBox Box(double x, double y, double heading, double vx, double vy, double length = 0.5,
              double width = 0.3) {
  return {{{x, y}, heading, length, width}, {vx, vy}};
}

// b moved by its velocity for t
OrientedBox At(const MovingBox& b, double t) {
  OrientedBox box = b.box;
  box.centre += t * b.velocity;
  return box;
}

TEST(TimeToCollision, HeadOnAtKnownSpeeds) {
  // fronts 10 − 0.25 − 0.25 = 9.5 m apart, closing at 1 + 1.5 m/s: 3.8 s
  const MovingBox ego = Box(0.0, 0.0, 0.0, 1.0, 0.0);
  const MovingBox car = Box(10.0, 0.0, M_PI, -1.5, 0.0);
  EXPECT_NEAR(*TimeToCollision(ego, car, 5.0), 3.8, 1e-12);
  EXPECT_NEAR(*TimeToCollision(car, ego, 5.0), 3.8, 1e-12);  // symmetric
  EXPECT_FALSE(TimeToCollision(ego, car, 3.0));              // beyond the horizon
}

TEST(TimeToCollision, CrossingPathsOverlapWhenBothIntervalsDo) {
  // the ego's x-extent meets the pedestrian's column [4.85, 5.15] during [4.6, 5.4] s, the
  // pedestrian's y-extent meets the ego's lane [-0.15, 0.15] during [4.7, 5.3] s
  const MovingBox ego = Box(0.0, 0.0, 0.0, 1.0, 0.0);
  const MovingBox ped = Box(5.0, -5.0, M_PI / 2, 0.0, 1.0, 0.3, 0.3);
  EXPECT_NEAR(*TimeToCollision(ego, ped, 10.0), 4.7, 1e-12);
  // 1 s later the pedestrian has passed before the ego arrives
  const MovingBox early = Box(5.0, -4.0, M_PI / 2, 0.0, 1.0, 0.3, 0.3);
  EXPECT_FALSE(TimeToCollision(ego, early, 10.0));
}

TEST(TimeToCollision, ParallelLanesNeverAndTouchingNow) {
  const MovingBox ego = Box(0.0, 0.0, 0.0, 1.0, 0.0);
  EXPECT_FALSE(TimeToCollision(ego, Box(2.0, 0.6, M_PI, -2.0, 0.0), 100.0));  // oncoming lane
  EXPECT_FALSE(TimeToCollision(ego, Box(1.0, 0.0, 0.0, 1.0, 0.0), 100.0));    // same speed ahead
  EXPECT_DOUBLE_EQ(*TimeToCollision(ego, Box(0.5, 0.0, 0.0, 0.0, 0.0), 1.0), 0.0);  // touching
  EXPECT_DOUBLE_EQ(*TimeToCollision(ego, Box(0.2, 0.1, 0.3, 0.0, 0.0), 1.0), 0.0);  // overlap
}

TEST(TimeToCollision, AgreesWithDenseSamplingOnRandomBoxes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), vel(-2.0, 2.0), yaw(-M_PI, M_PI),
      size(0.1, 0.8);
  const double horizon = 3.0, dt = 1e-3;
  int hits = 0;
  // drawn one by one: the order in which a call's arguments are evaluated is unspecified
  // (GCC and clang differ), and the sample must be the same with either compiler
  const auto draw = [&] {
    const double x = pos(rng), y = pos(rng), heading = yaw(rng), vx = vel(rng), vy = vel(rng);
    const double length = size(rng), width = size(rng);
    return Box(x, y, heading, vx, vy, length, width);
  };
  for (int k = 0; k < 300; ++k) {
    const MovingBox a = draw();
    const MovingBox b = draw();
    const std::optional<double> ttc = TimeToCollision(a, b, horizon);
    // the first sampled overlap, if any
    std::optional<double> first;
    for (double t = 0.0; t <= horizon && !first; t += dt) {
      if (Overlap(At(a, t), At(b, t))) first = t;
    }
    if (!ttc) {
      EXPECT_FALSE(first) << "case " << k << ": sampled overlap at " << first.value_or(-1.0);
      continue;
    }
    ++hits;
    ASSERT_TRUE(first || *ttc > horizon - dt) << "case " << k << ": ttc " << *ttc;
    if (first) {
      EXPECT_NEAR(*ttc, *first, dt) << "case " << k;
    }
  }
  EXPECT_GT(hits, 10);  // the sample holds collisions, not only misses (19 of 300)
}

TEST(ClassifyContact, StoppedRearEndedOrAtFault) {
  const MovingBox ahead = Box(0.5, 0.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(ClassifyContact(Box(0.0, 0.0, 0.0, 0.05, 0.0), ahead), ContactKind::kEgoStopped);
  EXPECT_EQ(ClassifyContact(Box(0.0, 0.0, 0.0, 0.06, 0.0), ahead), ContactKind::kAtFault);
  // behind the rear face and closing: rear-ended, whichever way the ego faces
  const MovingBox ego = Box(1.0, 1.0, M_PI / 2, 0.0, 0.5);
  EXPECT_EQ(ClassifyContact(ego, Box(1.0, 0.52, M_PI / 2, 0.0, 1.0)), ContactKind::kRearEnded);
  // the ego reversing into an agent standing behind it is its own fault
  EXPECT_EQ(ClassifyContact(Box(1.0, 1.0, M_PI / 2, 0.0, -0.5), Box(1.0, 0.52, M_PI / 2, 0, 0)),
            ContactKind::kAtFault);
  // behind but moving away (the ego backed into it): its fault too
  EXPECT_EQ(ClassifyContact(Box(1.0, 1.0, M_PI / 2, 0.0, -0.5), Box(1.0, 0.52, M_PI / 2, 0, -0.2)),
            ContactKind::kAtFault);
}

}  // namespace
}  // namespace ddp::twin
