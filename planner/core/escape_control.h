#pragma once

/// @file
/// Text from input (a file name, a key, a value) shown in a message: every control character
/// escaped, so that a message stays one line and a scenario or problem file cannot write raw
/// terminal escapes (ESC [ ...) to whoever reads the error. `plan`'s and the twin's error
/// builders all use this one helper.

#include <string>
#include <string_view>

namespace ddp::planner {

/// The text with every control character (and DEL) written as an escape (\n, \t, \r, \xNN).
std::string EscapeControl(std::string_view text);

/// A name or path for a message: EscapeControl'd, and "(no name)" when it is empty, so that a
/// message never reads "'': ..." or ": field: ...".
std::string ShownName(std::string_view text);

}  // namespace ddp::planner
