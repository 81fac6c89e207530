#pragma once

/// @file
/// Numbers read from a command line: every option parsed from text must be a finite number
/// (CLI11's own Range lets "nan" through, since every comparison with NaN is false, and
/// std::strtod reads "nan", "inf" and "infinity"). Header-only so that `plan` and `twin` use
/// the same check; needs CLI11, which only the executables link.

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <sstream>
#include <string>

namespace ddp::planner {

/// The whole of `text` as a finite double, or nothing ("nan", "inf", "1e999", "2x", "").
inline std::optional<double> ParseFiniteDouble(const std::string& text) {
  if (text.empty()) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(x)) {
    return std::nullopt;
  }
  return x;
}

/// A CLI11 check: a finite number in [lo, hi]. CLI11 puts the option's name in front of the
/// message ("--probability-floor: must be a finite number in [0, 1], got nan").
inline CLI::Validator FiniteRange(double lo, double hi) {
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  const std::string desc = range.str();
  return CLI::Validator(
      [lo, hi, desc](std::string& text) -> std::string {
        const std::optional<double> x = ParseFiniteDouble(text);
        if (!x || *x < lo || *x > hi) {
          return "must be a finite number in " + desc + ", got " + text;
        }
        return {};
      },
      "FINITE in " + desc, "FiniteRange");
}

}  // namespace ddp::planner
