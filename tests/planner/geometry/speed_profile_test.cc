#include "planner/geometry/speed_profile.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ddp::planner {
namespace {

TEST(SpeedProfileTest, ConstantIntegratesLinearly) {
  const SpeedProfile p = SpeedProfile::Constant(0.7);
  EXPECT_DOUBLE_EQ(p.SpeedAt(3.0), 0.7);
  EXPECT_NEAR(p.Distance(1.0, 3.0), 1.4, 1e-12);
}

TEST(SpeedProfileTest, PiecewiseLinearIntegratesExactly) {
  // 0 m/s at t=1 rising to 2 m/s at t=3, then held
  const SpeedProfile p = SpeedProfile::Piecewise({{1.0, 0.0}, {3.0, 2.0}});
  EXPECT_DOUBLE_EQ(p.SpeedAt(0.0), 0.0);
  EXPECT_DOUBLE_EQ(p.SpeedAt(2.0), 1.0);
  EXPECT_DOUBLE_EQ(p.SpeedAt(10.0), 2.0);
  EXPECT_NEAR(p.Distance(0.0, 3.0), 2.0, 1e-12);  // triangle ½·2·2
  EXPECT_NEAR(p.Distance(0.0, 4.0), 4.0, 1e-12);  // plus 1 s at 2 m/s
  EXPECT_NEAR(p.Distance(2.0, 3.0), 1.5, 1e-12);  // trapezoid (1+2)/2
}

TEST(SpeedProfileTest, RejectsBadKnots) {
  EXPECT_THROW(SpeedProfile::Piecewise({}), std::invalid_argument);
  EXPECT_THROW(SpeedProfile::Piecewise({{1, 1}, {1, 2}}), std::invalid_argument);
  EXPECT_THROW(SpeedProfile::Piecewise({{0, -1}}), std::invalid_argument);
  EXPECT_THROW(SpeedProfile::Constant(-0.1), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::planner
