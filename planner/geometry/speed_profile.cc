#include "planner/geometry/speed_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace ddp::planner {

SpeedProfile SpeedProfile::Constant(double v) {
  if (!std::isfinite(v) || v < 0) throw std::invalid_argument("speed must be finite and >= 0");
  return SpeedProfile({{0.0, v}});
}

SpeedProfile SpeedProfile::Piecewise(std::vector<SpeedKnot> knots) {
  if (knots.empty()) throw std::invalid_argument("speed profile needs at least one [t, v] knot");
  for (size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i].t) || !std::isfinite(knots[i].v) || knots[i].v < 0) {
      throw std::invalid_argument("speed knot " + std::to_string(i) +
                                  " must have finite t and finite v >= 0");
    }
    if (i > 0 && knots[i].t <= knots[i - 1].t) {
      throw std::invalid_argument("speed knot " + std::to_string(i) +
                                  ": times must be strictly increasing");
    }
  }
  return SpeedProfile(std::move(knots));
}

double SpeedProfile::SpeedAt(double t) const {
  if (t <= knots_.front().t) return knots_.front().v;
  if (t >= knots_.back().t) return knots_.back().v;
  auto it = std::upper_bound(knots_.begin(), knots_.end(), t,
                             [](double tt, const SpeedKnot& k) { return tt < k.t; });
  const SpeedKnot& b = *it;
  const SpeedKnot& a = *(it - 1);
  return a.v + (b.v - a.v) * (t - a.t) / (b.t - a.t);
}

double SpeedProfile::DistanceFromZero(double t) const {
  // integral of the piecewise-linear speed from the first knot's time to t (negative before)
  const double t_first = knots_.front().t;
  if (t <= t_first) return knots_.front().v * (t - t_first);
  double d = 0.0;
  for (size_t i = 0; i + 1 < knots_.size(); ++i) {
    const SpeedKnot& a = knots_[i];
    const SpeedKnot& b = knots_[i + 1];
    if (t <= a.t) return d;
    const double te = std::min(t, b.t);
    const double ve = a.v + (b.v - a.v) * (te - a.t) / (b.t - a.t);
    d += 0.5 * (a.v + ve) * (te - a.t);  // trapezoid: exact for a linear segment
    if (t <= b.t) return d;
  }
  return d + knots_.back().v * (t - knots_.back().t);
}

double SpeedProfile::Distance(double t0, double t1) const {
  return DistanceFromZero(t1) - DistanceFromZero(t0);
}

}  // namespace ddp::planner
