#pragma once

/// @file
/// The planner's answer (FORMATS.md §2): a trunk shared up to decision_step, then one
/// branch per future, each with the side it takes of every obstacle of its future.

#include <string>
#include <vector>

#include "planner/core/planning_problem.h"
#include "planner/core/trajectory.h"

namespace ddp::planner {

/// The side of an obstacle a branch takes.
enum class Side {
  kBefore,  ///< the ego passes first: s_k ≥ s_hi at every constrained step
  kAfter,   ///< the ego yields: s_k ≤ s_lo at every constrained step
  kNone,    ///< neither holds: only in branches classified after the fact rather than
            ///< planned to a side (emergency, dropped, and a rest wait whose car stands
            ///< inside an obstacle it cannot leave; a fallback only for futures other
            ///< than the revealed one)
};

/// "before", "after", "none".
const char* ToString(Side side);

enum class PlanStatus {
  kOk,         ///< a solved plan, or waiting at rest where moving is infeasible (stats.rest_wait)
  kFallback,   ///< a branch of the previous plan, shifted one step, that still avoids the
               ///< current obstacles of the revealed (most probable) future
  kEmergency,  ///< a jerk-limited stop at a_min: nothing feasible was found and no branch of
               ///< the previous plan still serves the revealed future
};

/// "ok", "fallback", "emergency".
const char* ToString(PlanStatus status);

struct PlanBranch {
  std::string future;
  double probability = 1.0;        ///< as weighted in the cost (renormalised after the floor)
  double input_probability = 1.0;  ///< as given in the problem
  bool dropped = false;            ///< below the probability floor: not planned for
  std::vector<Side> decisions;     ///< one per obstacle of that future, in input order
  BranchTrajectory trajectory;
};

/// How the plan was found; written under "stats" in the plan JSON.
struct PlanStats {
  std::vector<int> basins;                   ///< basins found per (kept) future
  std::vector<int> basins_cut;               ///< partial assignments the enumeration cap left out
  int problems = 0;                          ///< multi-future problems (basin pairings) formed
  int problems_solved = 0;                   ///< of those, how many reached the QP solver
  int qp_solves = 0;                         ///< QPs solved, decision-time search included
  double solve_ms = 0.0;                     ///< wall time of the whole planning call
  std::vector<std::string> dropped_futures;  ///< below the probability floor
  std::string solver;                        ///< QP backend used
  int reveal_step = 0;                       ///< the step nearest the reveal time (search mode)
  bool rest_wait = false;  ///< an ok plan that holds the car at rest: no QP was feasible from rest
  /// The fail-safe stop (planner/decide/failsafe.h), when the caller asked for one: "verified"
  /// (the plan leaves one: failsafe_branch followed to failsafe_step, then a stop), "previous"
  /// (it did not, or no QP was feasible: the last verified stop, one step on, is driven:
  /// status fallback), "brake" (neither: an emergency stop now, which avoids the set), "none"
  /// (nothing avoids it, the emergency stop included: the plan as made is driven), "rest" (a
  /// rest wait: standing is the stop); empty when no fail-safe was asked for.
  std::string failsafe;
  int failsafe_branch = -1;  ///< index into branches of the verified stop's branch
  int failsafe_step = -1;    ///< step where its braking starts
};

struct Plan {
  PlanStatus status = PlanStatus::kEmergency;
  PlannerKind planner = PlannerKind::kMulti;
  Horizon horizon;
  int decision_step = 0;
  double cost = 0.0;
  PlanStats stats;
  std::vector<PlanBranch> branches;
};

/// The branch the car follows: the trunk is every branch's, and after the decision step the
/// car drives the branch of the currently most probable future (the first among equals).
int BranchToFollow(const Plan& plan);

}  // namespace ddp::planner
