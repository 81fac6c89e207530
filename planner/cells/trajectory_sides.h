#pragma once

/// @file
/// Which side of each obstacle a trajectory is on, in continuous time: the after-the-fact
/// reading of a trajectory that was not planned to a side (a fallback's shifted plan, an
/// emergency stop, a dropped future's branch), against the same per-step bounds the planner
/// plans with (planner/cells/obstacle_steps).

#include <vector>

#include "planner/core/limits.h"
#include "planner/core/plan.h"
#include "planner/core/st_obstacle.h"
#include "planner/core/trajectory.h"

namespace ddp::planner {

/// The side of every obstacle of `future` for `trajectory`, in obstacle order: kAfter where
/// it yields at every step the obstacle constrains (s_k ≤ lo + 1e-4), kBefore where it passes
/// (s_k ≥ hi − 1e-4), kNone where it meets the obstacle (the bounds of StepIntervals;
/// 1e-4 m is the tolerance of FORMATS.md §2). An obstacle that constrains no step is
/// kAfter.
std::vector<Side> ClassifySides(const BranchTrajectory& trajectory, const Future& future,
                                const Horizon& horizon, const Limits& limits);

}  // namespace ddp::planner
