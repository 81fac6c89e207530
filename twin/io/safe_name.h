#pragma once

/// @file
/// Names from input (a scenario's, an agent's, a future's) are data, never code or paths: they
/// become parts of file names (the report's plots, `twin sweep --media`), of gnuplot scripts and
/// of messages, so a scenario file shared between people can neither run a command nor make a
/// file outside the output folder. The scenario parser keeps every name to the safe set
/// (models/FORMATS.md §3), and each file name built from a name joins its folder through
/// PathInside, which refuses one that would leave it.

#include <cstddef>
#include <filesystem>
#include <string_view>

namespace ddp::twin {

/// Most characters of a scenario, agent or future name.
inline constexpr std::size_t kMaxNameLength = 64;

/// The safe set in words (the parser's messages say it).
inline constexpr std::string_view kSafeNameRule =
    "1 to 64 characters of A-Z a-z 0-9 _ . -, the first neither '.' nor '-'";

/// Whether `name` lies in the safe set: 1 to kMaxNameLength characters of [A-Za-z0-9_.-], the
/// first neither '.' (a hidden file, "..") nor '-' (read as an option by the programs we run).
bool IsSafeName(std::string_view name);

/// dir / file_name, for a file name built from input. Throws std::invalid_argument unless
/// file_name is a single path component (not empty, not "." or "..", no '/' and no NUL), so the
/// path names a file directly inside dir.
std::filesystem::path PathInside(const std::filesystem::path& dir, std::string_view file_name);

}  // namespace ddp::twin
