// Numbers as text, one reading for every option and YAML field (issue #18: `--margin 0x10`
// was 16 m, " 1" and "" were read, `--seed -1` wrapped to 2^64 - 1).

#include "planner/core/plain_number.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

namespace ddp::planner {
namespace {

TEST(PlainNumberTest, ReadsPlainDecimalsOnly) {
  EXPECT_EQ(ParsePlainNumber("0.25"), 0.25);
  EXPECT_EQ(ParsePlainNumber("-1e3"), -1000.0);
  EXPECT_EQ(ParsePlainNumber("+.5"), 0.5);
  EXPECT_EQ(ParsePlainNumber("5."), 5.0);
  EXPECT_EQ(ParsePlainNumber("0"), 0.0);
  EXPECT_EQ(ParsePlainNumber("0.001E+2"), 0.1);
  for (const char* bad :
       {"",       " ",   " 1",    "1 ",  "\t1", "1\n", "0x10",  "0X1p3",    "010",  "-01",
        "0o7",    "0b1", "1_000", "nan", "NaN", "inf", "-inf",  "infinity", ".inf", "1e999",
        "1e-400", "1e",  "e1",    ".",   "-",   "+",   "1.2.3", "1,5",      "2x",   "١"}) {
    EXPECT_FALSE(ParsePlainNumber(bad).has_value()) << "'" << bad << "'";
  }
}

TEST(PlainNumberTest, IntegersAreWholeAndWithinSixtyFourBits) {
  EXPECT_EQ(ParsePlainInteger("0"), 0);
  EXPECT_EQ(ParsePlainInteger("-1"), -1);  // the caller's range refuses it, never a wrap
  EXPECT_EQ(ParsePlainInteger("9223372036854775807"), std::numeric_limits<std::int64_t>::max());
  for (const char* bad : {"", "1.0", "1e3", "0x10", "010", " 1", "1 ", "9223372036854775808",
                          "-9223372036854775809", "18446744073709551615", "+"}) {
    EXPECT_FALSE(ParsePlainInteger(bad).has_value()) << "'" << bad << "'";
  }
}

TEST(PlainNumberTest, TheShapeCheckAloneAsTheYamlReaderUsesIt) {
  EXPECT_TRUE(IsPlainDecimal("12", true));
  EXPECT_FALSE(IsPlainDecimal("1.5", true));
  EXPECT_TRUE(IsPlainDecimal("1.5", false));
  EXPECT_FALSE(IsPlainDecimal("00", false));
  EXPECT_TRUE(IsPlainDecimal("0.0", false));
}

}  // namespace
}  // namespace ddp::planner
