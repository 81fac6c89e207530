#pragma once

/// @file
/// The one validation of planning problems, limits and weights: `plan` (planner/io/
/// problem_json), the planner library (SpeedPlanner::MakePlan) and the twin's scenario loader
/// all call it, so a value one of them rejects is rejected by all, with the same message.
/// Ranges are what is physically meaningful for a 1/10-scale car, with a wide margin (README
/// "Limits"); sizes are those of planner/core/input_limits.h.

#include <string>

#include "planner/core/input_error.h"
#include "planner/core/limits.h"
#include "planner/core/planning_problem.h"

namespace ddp::planner {

/// An invalid value: `field()` is its path relative to the object validated ("v_max" from
/// ValidateLimits, "limits.v_max" or "futures[1].obstacles[3].samples[0].t" from
/// ValidateProblem), `reason()` what is wrong; what() is "field: reason". Bad input (exit
/// status 2 of `plan` and `twin`).
class ValidationError : public InputError {
 public:
  ValidationError(const std::string& field, const std::string& reason);
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }
  /// The same error with `prefix` put in front of the field ("limits" + "v_max").
  ValidationError Within(const std::string& prefix) const;

 private:
  std::string field_;
  std::string reason_;
};

/// Physical ranges (SI units). A 1/10-scale car tops out near 20 m/s, brakes and accelerates
/// at about 1 g and changes its acceleration within tens of milliseconds; the bounds leave a
/// wide margin above that and keep every square in the cost finite and well scaled.
inline constexpr double kMaxSpeed = 30.0;          ///< v_max, v_ref (m/s)
inline constexpr double kMaxInitialSpeed = 60.0;   ///< measured ego.v (m/s)
inline constexpr double kMaxAcceleration = 50.0;   ///< |a_min|, a_max (m/s²)
inline constexpr double kMaxInitialAccel = 100.0;  ///< measured |ego.a| (m/s²)
inline constexpr double kMaxJerk = 1000.0;         ///< |j_min|, j_max (m/s³)
inline constexpr double kMinDt = 1e-3;             ///< dt (s)
inline constexpr double kMaxDt = 1.0;              ///< dt (s)
inline constexpr double kMaxWeight = 1e4;          ///< w_v, w_a, w_j, w_s
inline constexpr double kMinJerkWeight = 1e-6;     ///< w_j: keeps the QP strictly convex
/// Arc lengths and times: no quantity of a 1/10-scale car is this large (the planner solves
/// relative to the ego, so a large but valid s costs no accuracy).
inline constexpr double kMaxMagnitude = 1e12;
/// Probabilities sum to 1 within this (FORMATS.md §1).
inline constexpr double kProbabilitySumTolerance = 1e-6;

/// v_max in (0, 30], a_min in [−50, 0), a_max in (0, 50], j_min in [−1000, 0),
/// j_max in (0, 1000]. Fields: "v_max", ...
void ValidateLimits(const Limits& limits);

/// v_ref in [0, 30]; w_v, w_a, w_s in [0, 1e4]; w_j in [1e-6, 1e4]. Fields: "v_ref", ...
void ValidateWeights(const Weights& weights);

/// Everything: dt in [1e-3, 1], steps in 1..kMaxSteps, ego (|s| ≤ 1e12, v in [0, 60],
/// |a| ≤ 100), limits, weights, the decision rule (times ≥ 0), 1..kMaxFutures futures
/// (futures × steps ≤ kMaxFutureSteps) with probabilities in [0, 1] summing to 1, and every
/// obstacle (1..kMaxSamplesPerBand samples, t strictly increasing, s_lo ≤ s_hi, |values| ≤
/// 1e12; at most kMaxObstaclesPerFuture per future and kMaxObstaclesTotal in all). Throws
/// ValidationError naming the first bad field.
void ValidateProblem(const PlanningProblem& problem);

}  // namespace ddp::planner
