// The report's statistics (twin/report/report_stats.h) against values computed by hand / from
// standard tables.

#include "twin/report/report_stats.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ddp::twin {
namespace {

TEST(ReportStats, StudentQuantilesMatchTheTable) {
  EXPECT_NEAR(StudentT975(1), 12.706, 1e-3);
  EXPECT_NEAR(StudentT975(4), 2.776, 1e-3);
  EXPECT_NEAR(StudentT975(30), 2.042, 1e-3);
  // beyond the table: the expansion (exact values 2.0211 at 40, 2.0003 at 60, 1.9840 at 100)
  EXPECT_NEAR(StudentT975(40), 2.0211, 2e-4);
  EXPECT_NEAR(StudentT975(60), 2.0003, 2e-4);
  EXPECT_NEAR(StudentT975(100), 1.9840, 2e-4);
  EXPECT_THROW(StudentT975(0), std::invalid_argument);
}

TEST(ReportStats, MeanIntervalIsTBased) {
  // 1, 2, 3, 4, 5: mean 3, s = √2.5, half width 2.776 · √2.5 / √5 = 1.963
  const MeanEstimate e = MeanWithCi({1, 2, 3, 4, 5});
  EXPECT_EQ(e.n, 5u);
  EXPECT_DOUBLE_EQ(e.mean, 3.0);
  EXPECT_NEAR(e.hi - e.mean, 1.9632, 1e-3);
  EXPECT_NEAR(e.mean - e.lo, 1.9632, 1e-3);
  const MeanEstimate one = MeanWithCi({7.5});
  EXPECT_EQ(one.lo, 7.5);
  EXPECT_EQ(one.hi, 7.5);
  EXPECT_EQ(MeanWithCi({}).n, 0u);
  const MeanEstimate same = MeanWithCi({2, 2, 2});
  EXPECT_EQ(same.lo, 2.0);
  EXPECT_EQ(same.hi, 2.0);
}

TEST(ReportStats, WilsonIntervalsBehaveAtTheEnds) {
  const RateEstimate none = RateWithCi(0, 10);
  EXPECT_EQ(none.rate, 0.0);
  EXPECT_EQ(none.lo, 0.0);
  EXPECT_NEAR(none.hi, 0.2775, 1e-3);  // 0 of 10: [0, 27.8 %]
  const RateEstimate all = RateWithCi(10, 10);
  EXPECT_EQ(all.hi, 1.0);
  EXPECT_NEAR(all.lo, 0.7225, 1e-3);
  const RateEstimate half = RateWithCi(5, 10);
  EXPECT_NEAR(half.lo, 0.2366, 1e-3);
  EXPECT_NEAR(half.hi, 0.7634, 1e-3);
  EXPECT_EQ(RateWithCi(0, 0).hi, 1.0);
  EXPECT_THROW(RateWithCi(3, 2), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::twin
