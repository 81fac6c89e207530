#pragma once

/// @file
/// A truth that deviates from every hypothesis (the report's robustness section, beyond the
/// paper): the agent plays its true script later or sooner, slower or faster than any
/// prediction says. The planner's hypotheses stay as scripted; only the twin's truth moves.

#include <string>

#include "planner/geometry/agent_motion.h"

namespace ddp::twin {

/// How the truth's script is transformed: s'(t) = s(k·(t − τ)) along the same route, where
/// s is the scripted arc length (0 before the script starts), τ the time shift and k the
/// speed scale.
struct TruthDeviation {
  /// τ (s): > 0 the agent waits at its start τ seconds longer than scripted; < 0 it starts
  /// |τ| sooner, i.e. at t = 0 it is already where the script puts it at k·|τ|.
  double time_shift_s = 0.0;
  /// k > 0: the script plays k times as fast (1.25: 25 % faster, the same route and stops).
  double speed_scale = 1.0;

  bool IsIdentity() const { return time_shift_s == 0.0 && speed_scale == 1.0; }
};

/// The scripted motion, deviated. Throws std::invalid_argument for a non-finite shift or a
/// scale that is not finite and > 0. A later start ramps its first speed in over 1 ms
/// centred on τ, so the distance travelled equals the ideal step's from τ + 0.5 ms on.
planner::AgentMotion DeviateMotion(const planner::AgentMotion& motion, const TruthDeviation& d);

}  // namespace ddp::twin
