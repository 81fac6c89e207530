#pragma once

/// @file
/// Runs independent jobs in child processes, at most `jobs` at a time, and returns their
/// results in job order. Each job runs in a fresh fork of the caller, so no state is shared
/// between jobs (MuJoCo, the QP registry, random generators): the results are exactly those
/// of running the jobs one after another in the caller, in any order (`twin report`'s
/// determinism). POSIX only.

#include <cstddef>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/io/exit_status.h"

namespace ddp::twin {

/// A job that threw in its child; what() is the child's message, status() the exit status
/// the command would give for it (its JobFailureReport), so a command's status does not
/// depend on whether the job ran in a child.
class ChildJobError : public std::runtime_error {
 public:
  ChildJobError(const std::string& message, int status)
      : std::runtime_error(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

/// Called in a child, inside the handler of the exception its job threw: the exit status and
/// the one line the command gives for it (e.g. 4 for a physics blow-up, 70 for a bug). None:
/// status 1 and what().
using JobFailureReport = std::function<planner::ExitReport()>;

/// Calls work(i) for i in [0, n) and returns the strings it returned, in order of i. With
/// jobs ≤ 1 everything runs in the calling process; otherwise each i runs in a forked child
/// that sends its string back through a pipe. A job that throws (or a child that dies) ends
/// the pool: the other children are waited for and ChildJobError is thrown with the message
/// and status of the lowest failing job (the one a serial run stops at). `done(i)` (optional) is
/// called in the parent as each job finishes. `check` (optional) is called before each job and,
/// with children, at least every 100 ms while they run (a stop signal's
/// StopSignals::ThrowIfReceived): whatever it — or anything else in the parent — throws first kills
/// every running child (SIGKILL: a job only computes, it writes no file) and reaps it, so no worker
/// outlives the pool.
std::vector<std::string> RunJobs(size_t n, int jobs, const std::function<std::string(size_t)>& work,
                                 const std::function<void(size_t)>& done = {},
                                 const JobFailureReport& report_failure = {},
                                 const std::function<void()>& check = {});

}  // namespace ddp::twin
