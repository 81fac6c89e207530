#pragma once

/// @file
/// The report's "robustness beyond the paper" table: per perturbation, level and planner, how
/// often the runs collided, needed an emergency stop, and reached the goal (a pure function
/// of the run metrics, like the claims).

#include <string>
#include <vector>

#include "twin/report/report_run.h"
#include "twin/report/report_stats.h"

namespace ddp::twin {

struct RobustnessRow {
  std::string perturbation;  ///< none, noise, shift, speed, latency
  double level = 0.0;
  std::string planner;
  RateEstimate collisions;
  RateEstimate emergencies;  ///< runs with at least one emergency stop
  RateEstimate fallbacks;    ///< runs with at least one fallback plan
  RateEstimate goal;         ///< runs that reached the goal
  MeanEstimate min_clearance_m;
};

/// In the runs' first-appearance order of (perturbation, level); planners multi,
/// most_likely, conservative within each.
std::vector<RobustnessRow> ComputeRobustness(const std::vector<ReportRun>& runs);

/// "observation noise × 2", "truth 0.5 s later", "truth 25 % faster", "actuation latency
/// 0.05 s", "none (the scenario as written)".
std::string DescribePerturbation(const std::string& perturbation, double level);

}  // namespace ddp::twin
