#include "planner/geometry/path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ddp::planner {
namespace {

TEST(PathTest, ArcLengthPointsAndHeadings) {
  const Path p({{0, 0}, {3, 0}, {3, 4}});
  EXPECT_DOUBLE_EQ(p.length(), 7.0);
  EXPECT_TRUE(p.PointAt(1.5).isApprox(Point2(1.5, 0)));
  EXPECT_TRUE(p.PointAt(5.0).isApprox(Point2(3, 2)));
  EXPECT_NEAR(p.HeadingAt(1.0), 0.0, 1e-12);
  EXPECT_NEAR(p.HeadingAt(4.0), M_PI / 2, 1e-12);
  // beyond the ends the path continues straight
  EXPECT_TRUE(p.PointAt(-1.0).isApprox(Point2(-1, 0)));
  EXPECT_TRUE(p.PointAt(8.0).isApprox(Point2(3, 5)));
}

TEST(PathTest, ProjectionGivesArcAndSignedLateralOffset) {
  const Path p({{0, 0}, {10, 0}});
  const PathProjection left = p.Project({4, 1.5});
  EXPECT_NEAR(left.s, 4.0, 1e-12);
  EXPECT_NEAR(left.lateral, 1.5, 1e-12);
  const PathProjection right = p.Project({6, -0.5});
  EXPECT_NEAR(right.lateral, -0.5, 1e-12);
  EXPECT_NEAR(p.Project({-2, 0}).s, 0.0, 1e-12);
  EXPECT_NEAR(p.Project({-2, 0}).distance, 2.0, 1e-12);
}

TEST(PathTest, RejectsDegenerateInput) {
  EXPECT_THROW(Path({{0, 0}}), std::invalid_argument);
  EXPECT_THROW(Path({{0, 0}, {0, 0}}), std::invalid_argument);
  EXPECT_THROW(Path({{0, 0}, {NAN, 1}}), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::planner
