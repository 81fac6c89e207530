#pragma once

/// @file
/// What the planner drives when no QP is feasible (paper §IV-A: "a backup plan of the
/// previous most probable solution"): the previous plan's most probable branch shifted one
/// step, or, without one, a jerk-limited stop at a_min.

#include "planner/core/limits.h"
#include "planner/core/trajectory.h"

namespace ddp::planner {

/// The branch advanced by one step: steps 1..N become 0..N−1 and one step is appended whose
/// jerk drives the acceleration toward zero within the jerk limits (speed kept ≥ 0).
BranchTrajectory ShiftOneStep(const BranchTrajectory& branch, const Horizon& horizon,
                              const Limits& limits);

/// Braking from x0: jerk j_min down to a_min, hold, and ease off (jerk j_max) so the car comes
/// to rest; once stopped it stays at rest. Dynamics hold exactly at every step except the one
/// where the car comes to rest, where v and a are set to zero (the car does not reverse).
BranchTrajectory EmergencyStop(const EgoState& x0, const Horizon& horizon, const Limits& limits);

}  // namespace ddp::planner
