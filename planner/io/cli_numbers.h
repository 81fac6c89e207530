#pragma once

/// @file
/// Numbers read from a command line, one way for every numeric option of `plan` and `twin`:
/// plain decimal like the YAML's (planner/core/plain_number.h) — no hexadecimal (`--margin
/// 0x10` is not 16 m), no spaces around it, no empty value read as "not given", no NaN or
/// infinity (CLI11's own Range lets "nan" through, since every comparison with NaN is false)
/// — and within the option's range, checked on the text before CLI11 converts it (so `--seed
/// -1` is refused instead of wrapping to 2^64 − 1). Header-only so that `plan` and `twin` use
/// the same checks; needs CLI11, which only the executables link (the twin library parses its
/// own option strings with planner::ParsePlainNumber directly).

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>

#include "planner/core/escape_control.h"
#include "planner/core/plain_number.h"

namespace ddp::planner {

/// The whole of `text` as a finite plain-decimal double, or nothing ("nan", "inf", "1e999",
/// "2x", "", "0x10", " 1").
inline std::optional<double> ParseFiniteDouble(const std::string& text) {
  return ParsePlainNumber(text);
}

/// A CLI11 check: a finite plain-decimal number in [lo, hi]. CLI11 puts the option's name in
/// front of the message ("--probability-floor: must be a finite number in [0, 1], got nan").
inline CLI::Validator FiniteRange(double lo, double hi) {
  std::ostringstream range;
  range << "[" << lo << ", " << hi << "]";
  const std::string desc = range.str();
  return CLI::Validator(
      [lo, hi, desc](std::string& text) -> std::string {
        const std::optional<double> x = ParseFiniteDouble(text);
        if (!x || *x < lo || *x > hi) {
          return "must be a finite number in " + desc + ", got '" + EscapeControl(text) + "'";
        }
        return {};
      },
      "FINITE in " + desc, "FiniteRange");
}

/// A CLI11 check: a whole plain-decimal number in lo..hi ("--seed: must be a whole number in
/// 0..9223372036854775807, got '-1'").
inline CLI::Validator WholeRange(std::int64_t lo, std::int64_t hi) {
  const std::string desc = std::to_string(lo) + ".." + std::to_string(hi);
  return CLI::Validator(
      [lo, hi, desc](std::string& text) -> std::string {
        const std::optional<std::int64_t> x = ParsePlainInteger(text);
        if (!x || *x < lo || *x > hi) {
          return "must be a whole number in " + desc + ", got '" + EscapeControl(text) + "'";
        }
        return {};
      },
      "WHOLE in " + desc, "WholeRange");
}

}  // namespace ddp::planner
