// Numbers from a command line are finite (issue #12: `plan --probability-floor nan` was
// accepted, since every comparison with NaN is false, and silently dropped a future).

#include "planner/io/cli_numbers.h"

#include <gtest/gtest.h>

#include <string>

namespace ddp::planner {
namespace {

TEST(CliNumbersTest, ParsesWholeFiniteNumbersOnly) {
  EXPECT_EQ(ParseFiniteDouble("0.25"), 0.25);
  EXPECT_EQ(ParseFiniteDouble("-1e3"), -1000.0);
  for (const char* bad :
       {"nan", "NaN", "-nan", "inf", "-inf", "infinity", "1e999", "0.5x", "", " ", "0x"}) {
    EXPECT_FALSE(ParseFiniteDouble(bad).has_value()) << bad;
  }
}

std::string ParseOption(const std::string& value) {
  CLI::App app;
  double x = 0.0;
  app.add_option("--p", x)->check(FiniteRange(0.0, 1.0));
  const std::string arg = "--p=" + value;
  const char* argv[] = {"prog", arg.c_str()};
  try {
    app.parse(2, argv);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  return "";
}

TEST(CliNumbersTest, FiniteRangeNamesTheOptionAndRejectsNanAndInfinity) {
  EXPECT_EQ(ParseOption("0"), "");
  EXPECT_EQ(ParseOption("1"), "");
  EXPECT_EQ(ParseOption("0.001"), "");
  for (const char* bad : {"nan", "inf", "-inf", "1.0000001", "-1e-300", "x"}) {
    const std::string err = ParseOption(bad);
    EXPECT_NE(err.find("--p"), std::string::npos) << bad << ": " << err;
    EXPECT_NE(err.find("finite"), std::string::npos) << bad << ": " << err;
  }
}

}  // namespace
}  // namespace ddp::planner
