#pragma once

/// @file
/// A scripted motion read by phase instead of clock time (README "Prediction that follows the
/// observation"): the phase φ of a script is the script time at which it puts the agent where
/// it is, so a scripted pause happens where the script put it, not when. S(φ) is the scripted
/// arc length at phase φ ≥ 0 (non-decreasing, held at the route's end); PhaseRange inverts it.

#include <utility>

#include "planner/geometry/agent_motion.h"

namespace ddp::planner {

/// The phases at which a script puts the agent at one arc length: one instant while it moves
/// there, the whole pause while it stands there.
struct PhaseInterval {
  double lo = 0.0;
  double hi = 0.0;
};

/// A script's arc length as a function of phase, and its inverse.
class PhaseProfile final {
 public:
  explicit PhaseProfile(AgentMotion motion);

  /// Scripted arc length at phase φ (0 for φ ≤ 0, at most the route's length).
  double ArcAt(double phase) const { return motion_.ArcAt(phase); }
  /// Scripted speed at phase φ (0 once the route's end is reached).
  double SpeedAt(double phase) const { return motion_.SpeedAt(phase); }
  /// The phases φ ≥ 0 with S(φ) = s, to 1e-9 s: [lo, hi] = [inf{φ: S(φ) ≥ s}, sup{φ: S(φ) ≤ s}].
  /// s ≤ 0: from 0 to the end of a scripted wait at the start; s at or beyond the farthest
  /// arc the script reaches: from the phase it gets there to +infinity (the script holds it).
  PhaseInterval PhaseRange(double s) const;
  /// The phase from which the script never moves again (route end or a final stop).
  double final_phase() const { return final_phase_; }
  /// The farthest arc length the script reaches.
  double final_arc() const { return final_arc_; }
  const AgentMotion& motion() const { return motion_; }

 private:
  // smallest φ with S(φ) > s (strict) or ≥ s, by bisection on [0, final_phase_]
  double FirstPhase(double s, bool strict) const;

  AgentMotion motion_;
  double final_phase_ = 0.0;
  double final_arc_ = 0.0;
};

}  // namespace ddp::planner
