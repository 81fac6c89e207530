#pragma once

/// @file
/// One run of `twin report` as the claims see it: the run metrics (FORMATS.md §4) plus
/// what the report adds — which seed index and perturbation it belongs to, how probable its
/// truth is, and the ego's speed when the truth was revealed. Typed throughout the report;
/// JSON only where runs.json is written and where a run crosses a process boundary.

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>

#include "planner/core/planning_problem.h"
#include "twin/episode/run_metrics.h"
#include "twin/report/perturbation.h"

namespace ddp::twin {

struct ReportRun {
  /// What the episode measured: its scenario, planner and truth, and the outcome the claims
  /// read (collided, min_clearance_m — infinite with no agent —, reached_goal,
  /// time_to_goal_s, max_brake_decel_mps2, min_speed_mps, fallbacks, emergencies).
  RunMetrics metrics;
  int seed_index = 0;      ///< 0 .. --seeds − 1
  std::uint64_t seed = 0;  ///< the scenario's seed + seed_index
  Perturbation perturbation;
  /// The truth's joint prior (product of each agent's truth probability).
  double truth_probability = 1.0;
  /// Whether the truth is a most probable joint future (else it is an "unlikely" truth).
  bool likely_truth = true;
  double a_min = 0.0;  ///< the ego's braking limit (m/s², < 0)
  /// The reveal (twin/episode/reveal_detector.h) and the true ego speed then; absent when
  /// the run never had two futures or never revealed.
  std::optional<double> reveal_s;
  std::optional<double> speed_at_reveal_mps;
  /// Its run id (twin/sweep/run_id.h); empty in a runs.json written before ids existed.
  std::string id;

  /// Whether `kind` made this run.
  bool By(planner::PlannerKind kind) const { return metrics.planner == planner::ToString(kind); }
};

/// The runs.json entry: the §4 metrics object with a "report" object added.
nlohmann::json ToJson(const ReportRun& run);

/// Reads a runs.json entry back; throws std::invalid_argument naming a missing field.
ReportRun ReportRunFromJson(const nlohmann::json& j);

/// Reads a §4 object back as ToJson(RunMetrics) wrote it: JSON has no infinity or NaN, so a
/// null min_clearance_m is infinite (no agent) and any other null number NaN. Throws
/// std::invalid_argument naming a missing field.
RunMetrics RunMetricsFromJson(const nlohmann::json& j);

}  // namespace ddp::twin
