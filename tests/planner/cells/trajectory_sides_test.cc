#include "planner/cells/trajectory_sides.h"

#include <gtest/gtest.h>

#include <vector>

#include "planner/cells/obstacle_steps.h"

namespace ddp::planner {
namespace {

const Horizon kH{0.1, 20};
const Limits kLim{3.0, -3.0, 2.0, -10.0, 10.0};

// Constant speed v from s = 0.
BranchTrajectory Cruise(double v) {
  BranchTrajectory b = BranchTrajectory::Starting({0.0, v, 0.0}, kH.steps);
  for (int k = 0; k < kH.steps; ++k) b.StepFrom(k, 0.0, kH.dt);
  return b;
}

Future With(std::vector<StObstacle> obstacles) {
  Future f;
  f.name = "f";
  f.obstacles = std::move(obstacles);
  return f;
}

TEST(TrajectorySidesTest, EachObstacleGetsTheSideTheTrajectoryTakes) {
  // at 1 m/s the ego is at s = 1.0..1.5 over t = 1.0..1.5
  const Future f = With({StObstacle::Rectangle("ahead", 1.0, 1.5, 3.0, 4.0),
                         StObstacle::Rectangle("behind", 1.0, 1.5, -2.0, -1.0),
                         StObstacle::Rectangle("across", 1.0, 1.5, 1.2, 1.3)});
  const std::vector<Side> sides = ClassifySides(Cruise(1.0), f, kH, kLim);
  EXPECT_EQ(sides, (std::vector<Side>{Side::kAfter, Side::kBefore, Side::kNone}));
}

TEST(TrajectorySidesTest, TheBoundsAreTheContinuousTimeOnesWithinTheTolerance) {
  const BranchTrajectory b = Cruise(1.0);
  // s_10 = 1.0: an obstacle from s = 1.0 over (0.9, 1.0] is yielded to only within δ + 1e-4
  const double delta = SubStepRollback(kH, kLim);
  const double lo = 1.0 + delta - 0.5e-4;
  EXPECT_EQ(ClassifySides(b, With({StObstacle::Rectangle("a", 0.95, 1.0, lo, 9.0)}), kH, kLim),
            std::vector<Side>{Side::kAfter});
  const double closer = 1.0 + delta - 2e-4;
  EXPECT_EQ(ClassifySides(b, With({StObstacle::Rectangle("a", 0.95, 1.0, closer, 9.0)}), kH, kLim),
            std::vector<Side>{Side::kNone});
}

TEST(TrajectorySidesTest, AnObstacleBeyondTheHorizonConstrainsNothing) {
  const Future f = With({StObstacle::Rectangle("late", 5.0, 6.0, 0.0, 1.0)});
  EXPECT_EQ(ClassifySides(Cruise(1.0), f, kH, kLim), std::vector<Side>{Side::kAfter});
  EXPECT_TRUE(ClassifySides(Cruise(1.0), With({}), kH, kLim).empty());
}

}  // namespace
}  // namespace ddp::planner
