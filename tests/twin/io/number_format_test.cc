// The twin's number formats (twin/io/number_format.h): fixed decimals without "-0.00", and
// printf's %g, which is also what a default std::ostream prints.

#include "twin/io/number_format.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <string>

namespace ddp::twin {
namespace {

TEST(NumberFormat, FixedRoundsToItsDecimals) {
  EXPECT_EQ(FormatFixed(14.123), "14.12");
  EXPECT_EQ(FormatFixed(0.125, 1), "0.1");  // printf rounds the binary value: 0.125 is exact
  EXPECT_EQ(FormatFixed(2.0, 0), "2");
  EXPECT_EQ(FormatFixed(0.0763, 3), "0.076");
  EXPECT_EQ(FormatFixed(-1.5), "-1.50");
  EXPECT_EQ(FormatFixed(-0.006), "-0.01");  // rounds away from zero: keeps its sign
}

TEST(NumberFormat, FixedNeverPrintsMinusZero) {
  EXPECT_EQ(FormatFixed(-1.9e-6), "0.00");  // the main job's min speed (twin run summary)
  EXPECT_EQ(FormatFixed(-0.0), "0.00");
  EXPECT_EQ(FormatFixed(-0.004, 2), "0.00");
  EXPECT_EQ(FormatFixed(-0.4, 0), "0");
  EXPECT_EQ(FormatFixed(-0.0004, 3), "0.000");
}

TEST(NumberFormat, FixedPrintsLargeValuesWhole) {
  const std::string big = FormatFixed(1e300, 1);
  EXPECT_EQ(big.size(), 303U);  // 301 digits, the point, one decimal: nothing cut off
  EXPECT_EQ(big.substr(0, 2), "10");
  EXPECT_EQ(big.substr(big.size() - 2), ".0");
}

TEST(NumberFormat, GeneralIsPrintfG) {
  EXPECT_EQ(FormatGeneral(0.5), "0.5");
  EXPECT_EQ(FormatGeneral(3.0), "3");
  EXPECT_EQ(FormatGeneral(-0.25), "-0.25");
  EXPECT_EQ(FormatGeneral(1e-7), "1e-07");
  EXPECT_EQ(FormatGeneral(1234567.0), "1.23457e+06");
  EXPECT_EQ(FormatGeneral(1234567.0, 10), "1234567");
  EXPECT_EQ(FormatGeneral(0.1 + 0.2, 9), "0.3");
  EXPECT_EQ(FormatGeneral(0.1 + 0.2, 17), "0.30000000000000004");
  EXPECT_EQ(FormatGeneral(12.3456, 4), "12.35");
}

TEST(NumberFormat, GeneralMatchesADefaultOstream) {
  for (const double v : {0.0, -0.0, 1.0 / 3.0, 2.5e-9, 6.02e23, -17.125, 100000.0, 1e6,
                         std::numeric_limits<double>::infinity()}) {
    std::ostringstream s;
    s << v;
    EXPECT_EQ(FormatGeneral(v), s.str()) << v;
  }
}

}  // namespace
}  // namespace ddp::twin
