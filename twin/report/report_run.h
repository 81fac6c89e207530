#pragma once

/// @file
/// One run of `twin report` as the claims see it: the run metrics (interfaces.md §4, kept
/// whole in runs.json) plus what the report adds — which seed index and perturbation it
/// belongs to, how probable its truth is, and the ego's speed when the truth was revealed.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace ddp::twin {

struct ReportRun {
  // identity
  std::string scenario;
  std::string planner;                       ///< multi, most_likely, conservative
  std::map<std::string, std::string> truth;  ///< agent → future
  int seed_index = 0;                        ///< 0 .. --seeds − 1
  std::uint64_t seed = 0;                    ///< the scenario's seed + seed_index
  std::string perturbation = "none";         ///< none, noise, shift, speed, latency
  double level = 0.0;                        ///< its level (× noise, s, × speed, s)
  /// The truth's joint prior (product of each agent's truth probability).
  double truth_probability = 1.0;
  /// Whether the truth is a most probable joint future (else it is an "unlikely" truth).
  bool likely_truth = true;
  double a_min = 0.0;  ///< the ego's braking limit (m/s², < 0)
  // outcome (the run metrics)
  bool collided = false;
  double min_clearance_m = 0.0;
  bool reached_goal = false;
  std::optional<double> time_to_goal_s;
  /// Largest deceleration: the metrics' max_brake_decel_mps2 (braking before any contact)
  /// where the build records it, else max_decel_mps2 (which includes an impact).
  double brake_decel_mps2 = 0.0;
  /// The metrics' min_speed_mps (≤ kStoppedSpeedMps: the car came to rest).
  double min_speed_mps = 0.0;
  int fallbacks = 0;
  int emergencies = 0;
  /// The first planning cycle whose futures were told apart after an uncertain one, and
  /// the true ego speed then; absent when the run never had two futures or never revealed.
  std::optional<double> reveal_s;
  std::optional<double> speed_at_reveal_mps;
  nlohmann::json metrics;  ///< the whole §4 object the run produced

  /// "agent=future,..." (or "-").
  std::string TruthText() const;
};

/// The runs.json entry: the §4 metrics object with a "report" object added.
nlohmann::json ToJson(const ReportRun& run);

/// Reads a runs.json entry back; throws std::invalid_argument naming a missing field.
ReportRun ReportRunFromJson(const nlohmann::json& j);

/// Fills the outcome fields from a §4 metrics object (and keeps it in run.metrics).
void SetOutcome(ReportRun& run, const nlohmann::json& metrics);

}  // namespace ddp::twin
