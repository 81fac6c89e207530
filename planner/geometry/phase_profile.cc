#include "planner/geometry/phase_profile.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace ddp::planner {

namespace {

// bisection to this width: far below one 1 kHz tick, so positions agree to < 1e-8 m
constexpr double kPhaseTolerance = 1e-9;

}  // namespace

PhaseProfile::PhaseProfile(AgentMotion motion) : motion_(std::move(motion)) {
  const std::vector<SpeedKnot>& knots = motion_.speed().knots();
  const double last_knot = std::max(0.0, knots.back().t);
  const double length = motion_.route().length();
  if (knots.back().v > 0.0) {
    // it moves on forever at the last speed: the route's end bounds the phase
    const double beyond =
        last_knot + std::max(0.0, length - motion_.ArcAt(last_knot)) / knots.back().v;
    final_phase_ = beyond;
  } else {
    final_phase_ = last_knot;
  }
  final_arc_ = motion_.ArcAt(final_phase_);
  // the script may stop earlier (route end before the last knot): find where S reaches its max
  final_phase_ = FirstPhase(final_arc_, false);
}

double PhaseProfile::FirstPhase(double s, bool strict) const {
  double lo = 0.0, hi = final_phase_;
  const auto reached = [&](double phase) {
    const double arc = motion_.ArcAt(phase);
    return strict ? arc > s : arc >= s;
  };
  if (reached(lo)) return lo;
  if (!reached(hi)) return std::numeric_limits<double>::infinity();
  while (hi - lo > kPhaseTolerance) {
    const double mid = 0.5 * (lo + hi);
    (reached(mid) ? hi : lo) = mid;
  }
  return hi;
}

PhaseInterval PhaseProfile::PhaseRange(double s) const {
  if (s >= final_arc_) return {final_phase_, std::numeric_limits<double>::infinity()};
  const double lo = FirstPhase(s, false);
  return {lo, std::max(lo, FirstPhase(s, true))};
}

}  // namespace ddp::planner
