#pragma once

/// @file
/// How one ST obstacle constrains the steps of a trajectory: the one definition every
/// consumer uses (the basins and through them the reach test, the approximate profiles of
/// Algorithms 1–3, the pairing, the QP bounds and their verification; and ClassifySides).
///
/// The paper's ST cells are continuous in time: the ego must stay out of the obstacle at
/// every instant, not only at the samples t_k = k·dt. Between steps the jerk is constant, so
/// the ego's s(t) is a cubic; with v ≥ 0 at both ends of a step it is non-decreasing except
/// for a dip where the quadratic v(t) goes below zero, and that dip is bounded:
///   for t in [t_k, t_{k+1}]:  s_k − δ ≤ s(t) ≤ s_{k+1} + δ,  δ = max(j_max, 0)·dt³/12
/// (the worst case is v_k = v_{k+1} = 0, a_k = −j_max·dt/2: the car rolls back δ and returns;
/// 0.83 mm at dt = 0.1 s, j_max = 10 m/s³). Hence, for every t in the obstacle's span:
///  - yield ("after"): s(t) ≤ s_lo(t) for t in (t_{k−1}, t_k] holds when
///      s_k ≤ min over (t_{k−1}, t_k] of s_lo − δ;
///  - pass ("before"): s(t) ≥ s_hi(t) for t in [t_k, t_{k+1}) holds when
///      s_k ≥ max over [t_k, t_{k+1}) of s_hi + δ.
/// The windows (t_{k−1}, t_k] (yield) and [t_k, t_{k+1}) (pass) each cover the horizon once,
/// so every instant of the span constrains exactly one step on each side; at the horizon's ends
/// the windows are the instants t_0 (yield) and t_N (pass): nothing before now or after the
/// horizon. The band is linear between its samples (FORMATS.md §1), so its min / max over a
/// window is at the window's ends (clipped to the span) or at a band sample inside it. On a
/// band sampled on the step grid this is the hull of the two samples of each step: the agent's
/// motion within the step. A rectangle on the grid gives the per-sample bounds of §1 exactly,
/// tightened by δ.

#include <vector>

#include "planner/core/limits.h"
#include "planner/core/st_obstacle.h"

namespace ddp::planner {

/// The steps an obstacle constrains, each with its bounds: intervals[i].lo is the yield
/// bound (s_k ≤ lo when the ego passes after it; +infinity where the yield window misses the
/// span), intervals[i].hi the pass bound (s_k ≥ hi when it passes before; −infinity where the
/// pass window misses it). Steps ascend; a step appears when either bound is finite.
struct ObstacleSteps {
  std::vector<int> steps;
  std::vector<SInterval> intervals;
};

/// δ above: the most the ego's s can fall below s_k (or rise above s_{k+1}) within step k
/// for a trajectory with v ≥ 0 at the steps and jerk ≤ j_max.
double SubStepRollback(const Horizon& horizon, const Limits& limits);

/// The per-step bounds of `obstacle` over steps 0..N (see the file comment).
ObstacleSteps StepIntervals(const StObstacle& obstacle, const Horizon& horizon,
                            const Limits& limits);

}  // namespace ddp::planner
