#include "planner/stack/stack_rates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ddp::planner {
namespace {

TEST(StackRates, TheDefaultsAreTheLoopsTenAndFiftyHertzOverFiveSeconds) {
  constexpr StackRates kRates;
  static_assert(kRates.HorizonSteps() == 50);  // usable where a constant is needed
  EXPECT_EQ(TicksPerPlan(kRates), 5);
}

TEST(StackRates, HorizonStepsRoundsAsLround) {
  for (const double x : {0.0, 0.49999999999999994, 0.5, 1.5, 2.5, 49.999999, 50.4, 50.5, -0.5, -1.5,
                         -2.4999, 1e15 + 0.5, 4e18}) {
    EXPECT_EQ(RoundHalfAwayFromZero(x), std::lround(x)) << x;
  }
  EXPECT_EQ(RoundHalfAwayFromZero(std::numeric_limits<double>::quiet_NaN()), 0);
  EXPECT_EQ(RoundHalfAwayFromZero(std::numeric_limits<double>::infinity()), 0);
  StackRates r;
  r.horizon_s = 2.06;
  r.plan_rate_hz = 20.0;
  EXPECT_EQ(r.HorizonSteps(), 41);
}

TEST(StackRates, WholePeriodsOnlyForAWholeNumberOfAtLeastOne) {
  EXPECT_EQ(WholePeriods(5.0), 5);
  EXPECT_EQ(WholePeriods(1.0 / (50.0 * 0.002)), 10);  // 50 Hz on a 2 ms physics step
  EXPECT_EQ(WholePeriods(3.0000000001), 3);
  EXPECT_FALSE(WholePeriods(3.5));
  EXPECT_FALSE(WholePeriods(3.00001));
  EXPECT_FALSE(WholePeriods(0.4));
  EXPECT_FALSE(WholePeriods(-2.0));
}

TEST(StackRates, TicksPerPlanRejectsRatesThatDoNotDivide) {
  StackRates r;
  r.plan_rate_hz = 15.0;
  EXPECT_THROW(TicksPerPlan(r), std::invalid_argument);
  r.plan_rate_hz = 0.0;
  EXPECT_THROW(TicksPerPlan(r), std::invalid_argument);
  r.plan_rate_hz = -10.0;
  r.track_rate_hz = -50.0;
  EXPECT_THROW(TicksPerPlan(r), std::invalid_argument);
  r = StackRates{};
  r.track_rate_hz = 100.0;
  EXPECT_EQ(TicksPerPlan(r), 10);
}

}  // namespace
}  // namespace ddp::planner
