#pragma once

/// @file
/// The delayed-decision speed planner end to end (paper §IV): per future the basins of the ST
/// cell planner, their approximate profiles (Algorithms 1–3) to filter and pair them across
/// futures, one multi-future QP per pairing with the decision step found by search, the best
/// plan, and the fallbacks when nothing is feasible. The baselines run through the same code.

#include <memory>
#include <optional>
#include <string>

#include "planner/cells/basins.h"
#include "planner/core/plan.h"
#include "planner/core/planning_problem.h"
#include "planner/decide/ego_frame.h"
#include "planner/decide/failsafe.h"
#include "planner/qp/qp_solver.h"

namespace ddp::planner {

struct PlannerOptions {
  /// QP backend by name (see QpSolverNames()); empty: the default backend. After
  /// construction, SpeedPlanner::options().solver names the backend in use.
  std::string solver;
  /// Futures less probable than this are dropped and the rest renormalised (stats say so).
  double probability_floor = 1e-3;
  BasinOptions basins;
  enum class Pairing {
    kClosest,     ///< pair each basin with the closest basin of every other future (c̄ problems)
    kExhaustive,  ///< every combination of basins (c̄^m problems), up to exhaustive_cap
  };
  Pairing pairing = Pairing::kClosest;
  size_t exhaustive_cap = 4096;
  /// Problems handed to the QP, best approximate cost first; the rest are filtered out.
  int max_problems = 16;
  /// After this many fallbacks in a row the planner brakes (the shifted plan runs out).
  int max_consecutive_fallbacks = 10;
  /// The car counts as at rest (a rest wait instead of a fallback or an emergency when nothing
  /// is feasible) at a speed and an acceleration no larger than these.
  double rest_speed = 0.01;  ///< m/s
  double rest_accel = 0.01;  ///< m/s²
};

/// Stateful only in what the world makes stateful: the previous plan (for the fallback) and
/// the count of fallbacks in a row; the backend keeps only its workspace (no warm start:
/// it was measured and dropped, README "Numbers"). One instance per planning loop.
class SpeedPlanner final {
 public:
  explicit SpeedPlanner(PlannerOptions options = {});
  /// With a given backend (options.solver is then ignored): tests and instrumentation.
  SpeedPlanner(PlannerOptions options, std::unique_ptr<QpSolver> solver);
  SpeedPlanner(const SpeedPlanner&) = delete;
  SpeedPlanner& operator=(const SpeedPlanner&) = delete;
  SpeedPlanner(SpeedPlanner&&) = default;
  SpeedPlanner& operator=(SpeedPlanner&&) = default;

  /// Plans one cycle. Throws ValidationError (planner/core/problem_validation.h) for an invalid
  /// problem; never throws for a valid one: infeasibility gives a fallback or an emergency plan.
  planner::Plan MakePlan(const PlanningProblem& problem);

  /// As above, and every plan driven leaves a fail-safe stop that avoids `failsafe.occupancy`
  /// (failsafe.h; README "Latency and the fail-safe stop"): an ok plan without one gives way
  /// to the last verified stop, one step on, if it still avoids the set (status fallback),
  /// else to an emergency stop now if that does (status emergency); when nothing avoids it the
  /// plan as made stays. With no QP feasible, the last verified stop comes before the shifted
  /// backup. stats.failsafe says which; the verified stop is kept for the next cycle.
  planner::Plan MakePlan(const PlanningProblem& problem, const FailsafeRequest& failsafe);

  /// Forgets the previous plan (a new episode).
  void Reset();

  const PlannerOptions& options() const { return options_; }

 private:
  // The trajectory when no QP is feasible and the car is moving: ShiftedBackup of the previous
  // plan while fewer than max_consecutive_fallbacks ran in a row (kFallback), else the
  // jerk-limited stop (kEmergency), on the path like `problem`; `revealed` is in `frame` (the
  // ego at s = 0). Sets *status.
  BranchTrajectory FallbackTrajectory(const PlanningProblem& problem, const Future& revealed,
                                      const EgoFrame& frame, PlanStatus* status);
  planner::Plan Make(const PlanningProblem& problem, const FailsafeRequest* failsafe);
  // The last verified fail-safe advanced one step to this problem, if it still avoids `set`.
  std::optional<BranchTrajectory> PreviousFailsafe(const PlanningProblem& problem,
                                                   const OccupancySet& set) const;

  PlannerOptions options_;
  std::unique_ptr<QpSolver> solver_;
  std::optional<planner::Plan> previous_;
  std::optional<BranchTrajectory> failsafe_;  // the last verified fail-safe stop, on the path
  int consecutive_fallbacks_ = 0;
};

}  // namespace ddp::planner
