#pragma once

/// @file
/// What `plan` and `twin` exit with when an exception escapes a command: bad input (an
/// InputError, planner/core/input_error.h) is the user's to fix; any other std::logic_error,
/// or an exception that is not a std::exception, is a bug in ddplan and says so; any other
/// std::exception (a write that fails, memory that runs out, a solver that cannot start) is a
/// failure of the run.

#include <string>

namespace ddp::planner {

/// The run failed (twin: also "a sweep expectation failed").
inline constexpr int kExitFailure = 1;
/// Bad input or usage: one line naming the option, the file or the field.
inline constexpr int kExitBadInput = 2;
/// A bug in ddplan: sysexits.h's EX_SOFTWARE ("internal software error").
inline constexpr int kExitInternalError = 70;
/// A run that signal N stopped (twin: the car told to brake, the outputs written) exits
/// kExitSignalBase + N, the status a shell gives a process that signal ended (130 for SIGINT).
inline constexpr int kExitSignalBase = 128;

/// What to tell the user about a failure: the exit status and one line (without the tool's
/// "plan: " prefix).
struct ExitReport {
  int status = kExitFailure;
  std::string message;
};

/// Appended to the message of an internal error.
inline constexpr const char* kInternalErrorAdvice =
    " (a bug in ddplan; please report it with the command line)";

/// The report of the exception being handled (call only inside a catch handler): an
/// InputError → kExitBadInput and its what(); another std::logic_error (invalid_argument,
/// out_of_range, ...) → kExitInternalError and "internal error: what() (a bug in ddplan; ...)";
/// another std::exception → kExitFailure and its what(); anything else → kExitInternalError.
ExitReport ReportCurrentException();

}  // namespace ddp::planner
