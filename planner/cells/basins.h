#pragma once

/// @file
/// The ST cell planner: per future, every convex corridor ("basin") obtained by passing each
/// obstacle either before it (ego ahead) or after it (ego yields), made monotone because the
/// car never reverses, and kept only if it is non-empty and reachable from the ego's state.
/// The worst case is 2^k basins (the appendix's "frogger" scene): enumeration is depth-first
/// with pruning and a cap, and reports how much the cap left out.

#include <Eigen/Dense>
#include <vector>

#include "planner/cells/obstacle_steps.h"
#include "planner/cells/reachability.h"
#include "planner/core/limits.h"
#include "planner/core/plan.h"
#include "planner/core/st_obstacle.h"

namespace ddp::planner {

/// One convex corridor of a future: lb ≤ s_k ≤ ub (N+1 entries; ±infinity where unbounded).
struct Basin {
  Eigen::VectorXd lb;
  Eigen::VectorXd ub;
  std::vector<Side> decisions;  ///< one per obstacle of the future, in input order
};

struct BasinSet {
  std::vector<Basin> basins;
  /// Partial assignments not explored because the cap or the node budget was reached
  /// (0: enumeration complete).
  int cut = 0;
};

struct BasinOptions {
  int cap = 64;              ///< at most this many basins per future
  long node_budget = 20000;  ///< at most this many partial assignments visited per future
};

/// Depth-first enumeration of the basins of one future. Obstacles are branched in order of
/// their first constrained step, which lets pruning cut early, "after" (yield) before
/// "before", so a capped enumeration keeps the corridors that can stop. Each obstacle bounds
/// the steps as StepIntervals says (continuous time; `limits` gives its sub-step rollback).
/// Bounds in the result are monotone: lb is the running max forward, ub the running min
/// backward.
BasinSet EnumerateBasins(const Future& future, const Horizon& horizon, const EgoState& x0,
                         const Limits& limits, const ReachEnvelope& reach,
                         const BasinOptions& options = {});

/// Finite corridor for the approximate profile: the basin clipped to the reach envelope.
void ClipToReach(const Basin& basin, const ReachEnvelope& reach, Eigen::VectorXd* lb,
                 Eigen::VectorXd* ub);

}  // namespace ddp::planner
