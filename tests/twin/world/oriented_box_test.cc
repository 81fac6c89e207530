#include "twin/world/oriented_box.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace ddp::twin {
namespace {

OrientedBox Box(double x, double y, double heading, double length, double width) {
  return {{x, y}, heading, length, width};
}

TEST(OrientedBoxTest, CornersAreCounterClockwiseFromRearRight) {
  const auto c = Corners(Box(1.0, 2.0, 0.0, 4.0, 2.0));
  EXPECT_TRUE(c[0].isApprox(Eigen::Vector2d(-1.0, 1.0)));
  EXPECT_TRUE(c[1].isApprox(Eigen::Vector2d(3.0, 1.0)));
  EXPECT_TRUE(c[2].isApprox(Eigen::Vector2d(3.0, 3.0)));
  EXPECT_TRUE(c[3].isApprox(Eigen::Vector2d(-1.0, 3.0)));
}

TEST(OrientedBoxTest, AlignedBoxesSideBySide) {
  const OrientedBox a = Box(0.0, 0.0, 0.0, 2.0, 1.0);
  EXPECT_NEAR(Distance(a, Box(5.0, 0.0, 0.0, 2.0, 1.0)), 3.0, 1e-12);
  EXPECT_NEAR(Distance(a, Box(0.0, -3.0, 0.0, 2.0, 1.0)), 2.0, 1e-12);
  // diagonal: corner to corner
  EXPECT_NEAR(Distance(a, Box(5.0, 4.0, 0.0, 2.0, 1.0)), std::hypot(3.0, 3.0), 1e-12);
}

TEST(OrientedBoxTest, TouchingAndOverlappingAreZero) {
  const OrientedBox a = Box(0.0, 0.0, 0.0, 2.0, 1.0);
  EXPECT_TRUE(Overlap(a, Box(2.0, 0.0, 0.0, 2.0, 1.0)));  // shared edge
  EXPECT_DOUBLE_EQ(Distance(a, Box(2.0, 0.0, 0.0, 2.0, 1.0)), 0.0);
  EXPECT_DOUBLE_EQ(Distance(a, Box(0.5, 0.2, 0.7, 2.0, 1.0)), 0.0);
  EXPECT_DOUBLE_EQ(Distance(a, Box(0.0, 0.0, 0.0, 0.5, 0.2)), 0.0);  // contained
}

TEST(OrientedBoxTest, RotatedCornerTowardsAFace) {
  // a unit square turned 45° whose corner points at the face x = 1 of the other box
  const OrientedBox a = Box(0.0, 0.0, 0.0, 2.0, 2.0);
  const OrientedBox b = Box(3.0, 0.0, std::numbers::pi / 4, 1.0, 1.0);
  EXPECT_NEAR(Distance(a, b), 2.0 - std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(Distance(b, a), Distance(a, b), 1e-15);
  EXPECT_FALSE(Overlap(a, b));
}

TEST(OrientedBoxTest, SeparatedOnlyAlongTheRotatedAxis) {
  // a thin plank across a's corner: the axis-aligned bounding boxes overlap, but the plank's
  // own thin axis (1, 1)/√2 separates them
  const OrientedBox a = Box(0.0, 0.0, 0.0, 2.0, 2.0);
  const OrientedBox b = Box(1.6, 1.6, -std::numbers::pi / 4, 3.0, 0.2);
  EXPECT_FALSE(Overlap(a, b));
  // a's corner (1, 1) to the plank's long face
  EXPECT_NEAR(Distance(a, b), 0.6 * std::sqrt(2.0) - 0.1, 1e-12);
}

TEST(OrientedBoxTest, DistanceIsInvariantUnderRigidMotion) {
  const OrientedBox a = Box(0.3, -0.2, 0.4, 0.58, 0.31);
  const OrientedBox b = Box(1.5, 0.7, -1.1, 0.3, 0.3);
  const double d = Distance(a, b);
  const double turn = 0.9;
  const Eigen::Rotation2Dd r(turn);
  const Eigen::Vector2d shift(4.0, -7.0);
  const OrientedBox a2 = {r * a.centre + shift, a.heading + turn, a.length, a.width};
  const OrientedBox b2 = {r * b.centre + shift, b.heading + turn, b.length, b.width};
  EXPECT_NEAR(Distance(a2, b2), d, 1e-12);
}

}  // namespace
}  // namespace ddp::twin
