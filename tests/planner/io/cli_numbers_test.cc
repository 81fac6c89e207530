// Numbers from a command line are finite (issue #12: `plan --probability-floor nan` was
// accepted, since every comparison with NaN is false, and silently dropped a future).

#include "planner/io/cli_numbers.h"

#include <gtest/gtest.h>

#include <cstdint>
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

// Parses `option=value` into a T checked by `check`: CLI11's message, or "" and *out set.
template <typename T>
std::string ParseWith(const std::string& option, const CLI::Validator& check,
                      const std::string& value, T* out) {
  CLI::App app;
  T x{};
  app.add_option(option, x)->check(check);
  const std::string arg = option + "=" + value;
  const char* argv[] = {"prog", arg.c_str()};
  try {
    app.parse(2, argv);
  } catch (const CLI::ParseError& e) {
    return e.what();
  }
  if (out != nullptr) *out = x;
  return "";
}

std::string ParseOption(const std::string& value) {
  return ParseWith<double>("--p", FiniteRange(0.0, 1.0), value, nullptr);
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

// Issue #18: plain decimal like the YAML's; an empty value is an error, not "not given".
TEST(CliNumbersTest, FiniteRangeTakesPlainDecimalsOnly) {
  for (const char* bad : {"0x0", "0x1p-2", " 0.5", "0.5 ", "00.5", ".5e"}) {
    const std::string err = ParseOption(bad);
    EXPECT_NE(err.find("--p: must be a finite number in [0, 1], got '"), std::string::npos)
        << "'" << bad << "': " << err;
  }
  // CLI11 refuses an empty value itself ("--p: 1 required ... missing"): never "not given"
  EXPECT_NE(ParseOption("").find("--p"), std::string::npos);
  EXPECT_EQ(ParseOption(".5"), "");
}

std::string ParseWhole(const std::string& value, std::uint64_t* out = nullptr) {
  return ParseWith("--n", WholeRange(0, 1000), value, out);
}

// Issue #18: `--seed -1` was 2^64 - 1 (CLI11 reads "-1" into an unsigned), "0x10" 16.
TEST(CliNumbersTest, WholeRangeChecksTheTextBeforeConversion) {
  std::uint64_t x = 0;
  EXPECT_EQ(ParseWhole("1000", &x), "");
  EXPECT_EQ(x, 1000U);
  EXPECT_EQ(ParseWhole("0", &x), "");
  EXPECT_EQ(x, 0U);
  EXPECT_NE(ParseWhole("").find("--n"), std::string::npos);
  for (const char* bad :
       {"-1", "1001", "0x10", "010", "1.0", "1e2", " 1", "18446744073709551615"}) {
    const std::string err = ParseWhole(bad);
    EXPECT_NE(err.find("--n: must be a whole number in 0..1000, got '"), std::string::npos)
        << "'" << bad << "': " << err;
  }
  // a control character in the value is escaped in the message
  EXPECT_NE(ParseWhole("1\033").find("got '1\\x1b'"), std::string::npos) << ParseWhole("1\033");
}

}  // namespace
}  // namespace ddp::planner
