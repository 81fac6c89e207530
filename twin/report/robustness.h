#pragma once

/// @file
/// The report's "robustness beyond the paper" table: per perturbation, level and planner, how
/// often the runs collided (at all, and at fault), needed an emergency stop, and reached the goal
/// and their lowest time-to-collision (a pure function of the run metrics, like the claims).

#include <optional>
#include <vector>

#include "planner/core/planning_problem.h"
#include "twin/report/perturbation.h"
#include "twin/report/report_run.h"
#include "twin/report/report_stats.h"

namespace ddp::twin {

struct RobustnessRow {
  Perturbation perturbation;
  planner::PlannerKind planner = planner::PlannerKind::kMulti;
  RateEstimate collisions;
  /// Runs with a contact that was the ego's fault (RunMetrics::at_fault_collided).
  RateEstimate at_fault;
  RateEstimate emergencies;  ///< runs with at least one emergency stop
  RateEstimate fallbacks;    ///< runs with at least one fallback plan
  RateEstimate goal;         ///< runs that reached the goal
  MeanEstimate min_clearance_m;
  /// The lowest minimum time-to-collision (s) of the row's runs (RunMetrics::
  /// min_time_to_collision_s), nothing when no run's extrapolation ever overlapped; and
  /// how many runs came within that horizon (a TTC at all).
  std::optional<double> min_ttc_s;
  RateEstimate with_ttc;
};

/// In the runs' first-appearance order of perturbations (kind and level); planners in
/// planner::kAllPlanners' order within each.
std::vector<RobustnessRow> ComputeRobustness(const std::vector<ReportRun>& runs);

}  // namespace ddp::twin
