#pragma once

/// @file
/// The one exception type for bad input: what a user gave (a command-line option, a file, a
/// field of a problem or a scenario, an output path, a device) is wrong, and the message says
/// where. It is the only failure `plan` and `twin` report as bad input (exit status 2); any
/// other std::logic_error that escapes is a bug in ddplan (planner/io/exit_status.h), as
/// Drake's DRAKE_THROW_UNLESS (the caller's mistake) differs from DRAKE_DEMAND (ours).

#include <stdexcept>

namespace ddp::planner {

/// Invalid input from the user of a command-line tool; what() names the option, the file or
/// the field. A precondition inside a library that only a bug can break throws a plain
/// std::invalid_argument (or another std::logic_error) instead.
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace ddp::planner
