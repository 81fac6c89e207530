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

namespace ddp::twin {

/// A job that threw in its child; what() is the child's message.
struct ChildJobError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Calls work(i) for i in [0, n) and returns the strings it returned, in order of i. With
/// jobs ≤ 1 everything runs in the calling process; otherwise each i runs in a forked child
/// that sends its string back through a pipe. A job that throws (or a child that dies) ends
/// the pool: the other children are waited for and ChildJobError is thrown with the first
/// failing job's message. `done(i)` (optional) is called in the parent as each job finishes.
std::vector<std::string> RunJobs(size_t n, int jobs,
                                 const std::function<std::string(size_t)>& work,
                                 const std::function<void(size_t)>& done = {});

}  // namespace ddp::twin
