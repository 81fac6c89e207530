#pragma once

/// @file
/// What the planner drives when no QP is feasible (paper §IV-A: "a backup plan of the
/// previous most probable solution"): a branch of the previous plan shifted one step while it
/// still avoids the revealed future's obstacles, or, without one, a jerk-limited stop at a_min.

#include <optional>

#include "planner/core/limits.h"
#include "planner/core/plan.h"
#include "planner/core/planning_problem.h"
#include "planner/core/st_obstacle.h"
#include "planner/core/trajectory.h"
#include "planner/decide/ego_frame.h"

namespace ddp::planner {

/// The branch advanced by one step: steps 1..N become 0..N−1 and one step is appended whose
/// jerk drives the acceleration toward zero within the jerk limits (speed kept ≥ 0).
BranchTrajectory ShiftOneStep(const BranchTrajectory& branch, const Horizon& horizon,
                              const Limits& limits);

/// Braking from x0: jerk j_min down to a_min, hold, and ease off (jerk j_max) so the car comes
/// to rest; once stopped it stays at rest. Dynamics hold exactly at every step except the one
/// where the car comes to rest, where v and a are set to zero (the car does not reverse).
BranchTrajectory EmergencyStop(const EgoState& x0, const Horizon& horizon, const Limits& limits);

/// The backup plan, only while it is still safe: a branch of `previous`, shifted one step to
/// now (ShiftOneStep), that avoids every current obstacle of `revealed` over the whole horizon
/// (ClassifySides: the continuous-time test the planner plans with) — `previous`'s branch for
/// that future first, then the others by probability, dropped ones never. Nothing when
/// `previous` is an emergency stop, has another horizon than `problem`, or no branch avoids
/// them. `problem` and `previous` are on the path, `revealed` in `frame` (the ego at s = 0),
/// where each candidate is checked; the result is on the path.
std::optional<BranchTrajectory> ShiftedBackup(const Plan& previous, const PlanningProblem& problem,
                                              const Future& revealed, const EgoFrame& frame);

}  // namespace ddp::planner
