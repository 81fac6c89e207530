#pragma once

/// @file
/// The headless regression: every scenario × every truth (each combination of the agents'
/// futures) × every planner, each run checked against the scenario's expectations.

#include <filesystem>
#include <string>
#include <vector>

#include "planner/core/planning_problem.h"
#include "twin/episode/episode.h"
#include "twin/episode/run_metrics.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {

/// One run of a sweep: a scenario with its truth set, and the planner.
struct SweepCase {
  Scenario scenario;
  planner::PlannerKind planner = planner::PlannerKind::kMulti;
};

/// Throws InputError naming both files when two scenarios share a `name`: a sweep's (and a
/// report's) relative expectations, media files and plots key on it, so the two would judge
/// and overwrite each other's runs.
void RequireDistinctNames(const std::vector<Scenario>& scenarios);

/// Scenarios × truths (agents' futures, last agent fastest) × planner::kAllPlanners, in that
/// order: a stable order, so shards are reproducible.
std::vector<SweepCase> EnumerateSweep(const std::vector<Scenario>& scenarios);

/// Cases i with i mod n = shard (0 ≤ shard < n): the split a batch system runs in parallel.
std::vector<SweepCase> Shard(std::vector<SweepCase> cases, int shard, int n);

/// What checking one run against its scenario's expectations found.
struct ExpectationReport {
  std::vector<std::string> failed;     ///< expectations that apply and do not hold
  /// Relative expectations (time_to_goal_vs) whose other run is not among the runs given,
  /// e.g. in one shard of a sweep: neither held nor failed.
  std::vector<std::string> unchecked;
};

/// Checks the run against every expectation of the scenario that applies to it; a relative
/// one compares with the run in `sweep` of the same scenario, truth and seed by the planner
/// it names.
ExpectationReport CheckExpectations(const Scenario& scenario, const RunMetrics& metrics,
                                    const std::vector<RunMetrics>& sweep);

/// The expectations of the scenario that apply to this run and do not hold, as messages
/// (relative ones, which need the other runs, are left out: CheckExpectations).
std::vector<std::string> FailedExpectations(const Scenario& scenario, const RunMetrics& metrics);

}  // namespace ddp::twin
