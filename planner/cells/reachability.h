#pragma once

/// @file
/// Outer bounds on where the ego can be at each step from its state under its limits. Used to
/// discard basins the car cannot reach ("cells" the ST planner must not propose) and to give
/// infinite corridor bounds a finite value for the approximate profile (Algorithm 1).

#include <Eigen/Dense>

#include "planner/core/limits.h"

namespace ddp::planner {

/// s_min[k] ≤ s_k ≤ s_max[k] for every trajectory that respects the limits, k = 0..N.
struct ReachEnvelope {
  Eigen::VectorXd s_min;
  Eigen::VectorXd s_max;
};

/// Relaxations of the hardest acceleration and the hardest braking: jerk at its limit until
/// the acceleration limit, speed clipped to [0, max(v0, v_max)] without the ramp-down the clip
/// would really need. Each step's increment is monotone in (v_k, a_k, a_{k+1}), which the
/// extreme profiles bound pointwise, so the envelope is a valid outer bound.
ReachEnvelope ComputeReachEnvelope(const Horizon& horizon, const EgoState& x0,
                                   const Limits& limits);

}  // namespace ddp::planner
