#pragma once

/// @file
/// The exit status and message of a `twin` command that ends with an exception, in one place
/// so that a report job failing in a child process (twin/report/process_pool) gives the same
/// status and line as the same failure in the parent: `twin report` exits alike with any
/// --jobs.

#include "planner/io/exit_status.h"

namespace ddp::twin {

/// The physics went unstable or MuJoCo failed (one line with the simulated time).
inline constexpr int kExitPhysicsUnstable = 4;

/// The report of the exception being handled (call only inside a catch handler), the message
/// without the "twin: " prefix: a stop signal (StopRequested) → 128 + N; a job that failed
/// in a child (ChildJobError) → the status the child found; PhysicsWarning, PhysicsUnstable,
/// MujocoError → kExitPhysicsUnstable; anything else as planner::ReportCurrentException (bad
/// input 2, a bug 70, another failure 1).
planner::ExitReport ReportCommandException();

}  // namespace ddp::twin
