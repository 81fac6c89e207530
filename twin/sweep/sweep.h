#pragma once

/// @file
/// The headless regression: every scenario × every truth (each combination of the agents'
/// futures) × every planner, each run checked against the scenario's expectations.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "planner/core/planning_problem.h"
#include "twin/episode/episode.h"
#include "twin/episode/run_metrics.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {

/// One run of a sweep: a scenario with its truth set, the planner, and the deviations it is
/// run under (none but for a robustness expectation's runs).
struct SweepCase {
  SweepCase(Scenario s, planner::PlannerKind p, RunPerturbation d = {})
      : scenario(std::move(s)), planner(p), perturbation(d) {}
  Scenario scenario;
  planner::PlannerKind planner = planner::PlannerKind::kMulti;
  RunPerturbation perturbation;
};

/// Throws InputError naming both files when two scenarios share a `name`: a sweep's (and a
/// report's) relative expectations, media files and plots key on it, so the two would judge
/// and overwrite each other's runs.
void RequireDistinctNames(const std::vector<Scenario>& scenarios);

/// Scenarios × truths (agents' futures, last agent fastest) × planner::kAllPlanners, in that
/// order: a stable order, so shards are reproducible. Unperturbed.
std::vector<SweepCase> EnumerateSweep(const std::vector<Scenario>& scenarios);

/// The perturbed runs the scenarios' robustness expectations need: per scenario, per distinct
/// perturbation (first appearance), the truths in EnumerateSweep's order and the planners in
/// planner::kAllPlanners' order for which an expectation of that perturbation applies, or
/// whose run a relative one (time_to_goal_vs) compares with. `twin sweep` runs them after
/// EnumerateSweep's cases, so a sweep without such expectations shards as before.
std::vector<SweepCase> EnumerateRobustness(const std::vector<Scenario>& scenarios);

/// What "observation noise × k" scales when a scenario has none (m and rad): the shipped
/// pedestrian scenario's noise.
inline constexpr double kReferenceObservationNoise = 0.02;

/// Observation noise × k; a noise-free scenario's reference noise × k.
ObservationNoise ScaleObservationNoise(ObservationNoise noise, double k);

/// Makes a run's scenario (its observation noise) and options (the truth's deviation, the
/// emulated VESC's actuation latency) the perturbation's; what it does not give stays.
void ApplyPerturbation(const RunPerturbation& perturbation, Scenario* scenario,
                       EpisodeOptions* options);

/// Cases i with i mod n = shard (0 ≤ shard < n): the split a batch system runs in parallel.
std::vector<SweepCase> Shard(std::vector<SweepCase> cases, int shard, int n);

/// What checking one run against its scenario's expectations found.
struct ExpectationReport {
  std::vector<std::string> failed;     ///< expectations that apply and do not hold
  /// Relative expectations (time_to_goal_vs) whose other run is not among the runs given,
  /// e.g. in one shard of a sweep: neither held nor failed.
  std::vector<std::string> unchecked;
};

/// Checks the run, made under `perturbation`, against every expectation of the scenario
/// that applies to it (its planner, truth and perturbation); a relative one compares with the
/// run in `sweep` of the same scenario, truth and seed by the planner it names (so `sweep`
/// holds only runs made under the same perturbation).
ExpectationReport CheckExpectations(const Scenario& scenario, const RunMetrics& metrics,
                                    const std::vector<RunMetrics>& sweep,
                                    const RunPerturbation& perturbation = {});

/// The expectations of the scenario that apply to this run and do not hold, as messages
/// (relative ones, which need the other runs, are left out: CheckExpectations).
std::vector<std::string> FailedExpectations(const Scenario& scenario, const RunMetrics& metrics);

}  // namespace ddp::twin
