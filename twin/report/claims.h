#pragma once

/// @file
/// The claims of `twin report`, computed from run metrics alone (a pure function: the same
/// runs give the same rows): the paper's claims — the delayed-decision planner never
/// collides, is never less safe than the conservative one, reaches the goal wherever it does
/// and sooner (under each truth and weighted by the futures' probabilities), the
/// most-likely planner collides or brakes at its limit when the unlikely future comes true,
/// and the delayed decision brakes less than the conservative planner but more than the
/// most-likely one before the reveal (paper §I, Fig. 1; §IV) — and claims of ours.
/// Only unperturbed runs (perturbation "none") count; the robustness section has the rest.
/// Runs are paired by scenario, truth and seed index: the three planners saw the same
/// observation noise.

#include <string>
#include <vector>

#include "twin/report/report_run.h"
#include "twin/report/report_stats.h"

namespace ddp::twin {

struct ClaimOptions {
  /// "Brakes at its limit": a peak deceleration of at least this fraction of |a_min| (the
  /// scenarios' expectations ask 2.5 of 3 m/s²: hard braking, not the comfortable ~1).
  double brake_limit_fraction = 0.8;
  /// multi is "less safe" on clearance only where it comes closer than conservative AND
  /// closer than this floor (m): staying 0.3 m away instead of 0.5 m is not less safe.
  double clearance_floor_m = 0.05;
};

enum class Verdict { kHolds, kFails, kNoData };

/// "holds", "fails", "no data".
const char* ToString(Verdict v);

struct LabelledRate {
  std::string label;
  RateEstimate rate;
};

struct LabelledMean {
  std::string label;
  MeanEstimate mean;
  std::string unit;
};

/// One row of the claims table.
struct ClaimRow {
  std::string id;     ///< P1.. (the paper's), O1.. (ours)
  bool paper = true;  ///< a claim of the paper, or one of ours
  std::string reference;  ///< where the paper says it ("§I"), or why we claim it
  std::string claim;
  size_t n = 0;       ///< runs or pairs it looked at
  std::string unit;   ///< what n counts ("runs", "pairs", ...)
  std::vector<LabelledRate> rates;
  std::vector<LabelledMean> means;
  Verdict verdict = Verdict::kNoData;
  std::string why;  ///< the numbers that decide the verdict, in words
};

/// Time to the goal, multi against conservative, for one scenario and truth; truth
/// "weighted" is the probability-weighted row of the scenario (per seed: Σ p·Δ over its
/// truths, renormalised over the truths present).
struct TimeRow {
  std::string scenario;
  std::string truth;
  double probability = 0.0;
  bool likely = false;
  size_t pairs = 0;  ///< seeds where both reached the goal
  MeanEstimate multi_s;
  MeanEstimate conservative_s;
  MeanEstimate gain_s;  ///< conservative − multi (> 0: multi sooner)
  double gain_percent = 0.0;
};

/// The ego's true speed when the futures were told apart, per planner.
struct RevealRow {
  std::string scenario;
  std::string truth;
  size_t n = 0;  ///< seeds where all three planners saw the reveal
  MeanEstimate reveal_s;
  MeanEstimate multi_mps;
  MeanEstimate most_likely_mps;
  MeanEstimate conservative_mps;
};

struct ClaimsReport {
  std::vector<ClaimRow> claims;
  std::vector<TimeRow> times;
  std::vector<RevealRow> reveals;
};

ClaimsReport ComputeClaims(const std::vector<ReportRun>& runs, const ClaimOptions& options = {});

}  // namespace ddp::twin
