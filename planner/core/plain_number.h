#pragma once

/// @file
/// Numbers written as text — a command-line option, a YAML scalar — read one way everywhere:
/// plain decimal only. std::strtod alone reads "0x10" as 16, skips leading spaces, and takes
/// "nan", "inf" and "1e999" (as infinity); YAML 1.1 readers take "010" as octal 8. Each of
/// those is refused here, so `--margin 0x10` and `margin: 0x10` fail alike instead of meaning
/// 16 m. `plan` and `twin` (planner/io/cli_numbers.h) and the twin's YAML reader
/// (twin/io/yaml_fields.h) all parse with these.

#include <cstdint>
#include <optional>
#include <string_view>

namespace ddp::planner {

/// Whether `text` is [sign] (digits [. digits*] | . digits) [(e|E) [sign] digits] — or, with
/// whole_only, [sign] digits — with no leading zero in the whole part ("0", "0.5" and "-0"
/// are fine, "010" is not), no spaces, no underscores, nothing else.
bool IsPlainDecimal(std::string_view text, bool whole_only);

/// The whole of `text` as a finite double when it is plain decimal; nothing otherwise ("nan",
/// "inf", "1e999", "0x10", " 1", "1 ", "2x", "").
std::optional<double> ParsePlainNumber(std::string_view text);

/// The whole of `text` as a 64-bit integer when it is plain decimal and whole ("-1" included:
/// the caller's range decides; an unsigned option never wraps it); nothing otherwise ("1.0",
/// "1e3", "0x10", "", past the 64-bit range).
std::optional<std::int64_t> ParsePlainInteger(std::string_view text);

}  // namespace ddp::planner
