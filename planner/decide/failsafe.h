#pragma once

/// @file
/// The fail-safe stop (README "Latency and the fail-safe stop"; Pek & Althoff's fail-safe
/// planning, the paper's catastrophic assertion extended to "no future at all was right"):
/// every plan the car drives must leave it a jerk-limited stop, branching off after the steps
/// already committed, that avoids the occupancy of every hypothesis of every agent at once (the
/// union), in continuous time, including while at rest to the end of the horizon. The stop may
/// first follow a branch of the plan for a while ("finish the pass, then stop"): a stop inside
/// an agent's path is worse than going on.

#include <optional>
#include <vector>

#include "planner/cells/obstacle_steps.h"
#include "planner/core/limits.h"
#include "planner/core/plan.h"
#include "planner/core/st_obstacle.h"
#include "planner/core/trajectory.h"

namespace ddp::planner {

/// What a fail-safe stop must avoid and how much of a plan is already committed.
struct FailsafeRequest {
  /// Every obstacle of every hypothesis of every agent, on the path (the problem's frame).
  std::vector<StObstacle> occupancy;
  /// Steps 0..committed_steps of the followed branch happen whatever the next cycle plans
  /// (the stack: one planning cycle; its latency is already before step 0).
  int committed_steps = 1;
};

/// A union of obstacles with their per-step bounds computed once (StepIntervals: the
/// continuous-time bounds the planner plans with).
class OccupancySet final {
 public:
  OccupancySet(const std::vector<StObstacle>& obstacles, const Horizon& horizon,
               const Limits& limits);

  /// Whether `trajectory` (N steps of the horizon) yields to or passes every obstacle at every
  /// instant: ClassifySides's test (1e-4 m tolerance) finding no kNone.
  bool Avoids(const BranchTrajectory& trajectory) const;

 private:
  std::vector<ObstacleSteps> steps_;
};

/// `branch` up to step k, then EmergencyStop from its state there (at rest to the end).
BranchTrajectory StopFrom(const BranchTrajectory& branch, int k, const Horizon& horizon,
                          const Limits& limits);

/// A verified fail-safe: the trajectory, the branch it follows and the step its stop starts.
struct Failsafe {
  BranchTrajectory trajectory;
  int branch = 0;
  int stop_step = 0;
};

/// The first stop that avoids `set`: StopFrom(b, k) for k = committed..N (the earliest stop
/// first: it commits to least), at each k the followed branch first, then the other branches
/// that agree with it over steps 0..committed (not dropped ones). Nothing when none avoids it.
std::optional<Failsafe> FindFailsafe(const Plan& plan, int follow, int committed,
                                     const OccupancySet& set, const Limits& limits);

}  // namespace ddp::planner
