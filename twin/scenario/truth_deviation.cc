#include "twin/scenario/truth_deviation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ddp::twin {

namespace {

// The ramp that stands in for the step from rest to the script's first speed at τ: the
// profile is piecewise linear and continuous, and a ramp symmetric about τ keeps the distance.
constexpr double kRamp = 1e-3;

// The route from arc length s0 on (the agent has already covered s0 at t = 0).
planner::Path RouteFrom(const planner::Path& route, double s0) {
  const double length = route.length();
  if (s0 <= 0.0) return route;
  // past the end: the agent stands at the end (a micrometre of route keeps its heading)
  if (s0 >= length - 1e-6) return planner::Path({route.PointAt(length - 1e-6), route.PointAt(length)});
  std::vector<planner::Point2> points{route.PointAt(s0)};
  const std::vector<planner::Point2>& all = route.points();
  for (size_t i = 1; i < all.size(); ++i) {
    if (route.SegmentStart(static_cast<int>(i)) > s0 + 1e-9) points.push_back(all[i]);
  }
  return planner::Path(std::move(points));
}

}  // namespace

planner::AgentMotion DeviateMotion(const planner::AgentMotion& motion, const TruthDeviation& d) {
  if (!std::isfinite(d.time_shift_s)) throw std::invalid_argument("time shift must be finite");
  if (!std::isfinite(d.speed_scale) || !(d.speed_scale > 0.0)) {
    throw std::invalid_argument("speed scale must be finite and > 0");
  }
  if (d.IsIdentity()) return motion;
  const double tau = d.time_shift_s, k = d.speed_scale;
  const planner::SpeedProfile& v = motion.speed();
  // v'(t) = k·v(k·(t − τ)): the script's knots at τ + t_i/k with k times their speed
  std::vector<planner::SpeedKnot> knots;
  double t_first = 0.0;
  if (tau > kRamp / 2) {
    knots.push_back({0.0, 0.0});
    knots.push_back({tau - kRamp / 2, 0.0});
    t_first = tau + kRamp / 2;
    knots.push_back({t_first, k * v.SpeedAt(0.0)});
  } else {
    // a shift below half the ramp is no shift; a negative one starts the script at u0
    const double u0 = tau < 0.0 ? -k * tau : 0.0;
    t_first = 0.0;
    knots.push_back({0.0, k * v.SpeedAt(u0)});
  }
  const double offset = tau > kRamp / 2 ? tau : std::min(tau, 0.0);
  for (const planner::SpeedKnot& knot : v.knots()) {
    const double t = offset + knot.t / k;
    if (t > t_first + 1e-12) knots.push_back({t, k * knot.v});
  }
  const double s0 = tau < 0.0 ? motion.ArcAt(-k * tau) : 0.0;
  return planner::AgentMotion(RouteFrom(motion.route(), s0),
                              planner::SpeedProfile::Piecewise(std::move(knots)));
}

}  // namespace ddp::twin
