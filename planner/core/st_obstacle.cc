#include "planner/core/st_obstacle.h"

#include <algorithm>
#include <utility>

namespace ddp::planner {

namespace {
constexpr double kTimeEps = 1e-9;
}  // namespace

StObstacle StObstacle::Rectangle(std::string agent, double t0, double t1, double s_lo,
                                 double s_hi) {
  StObstacle o;
  o.agent = std::move(agent);
  o.samples.push_back({t0, s_lo, s_hi});
  if (t1 > t0) o.samples.push_back({t1, s_lo, s_hi});
  return o;
}

std::optional<SInterval> StObstacle::BlockedAt(double t) const {
  if (samples.empty()) return std::nullopt;
  if (t < samples.front().t - kTimeEps || t > samples.back().t + kTimeEps) return std::nullopt;
  if (samples.size() == 1 || t <= samples.front().t) {
    return SInterval{samples.front().s_lo, samples.front().s_hi};
  }
  if (t >= samples.back().t) return SInterval{samples.back().s_lo, samples.back().s_hi};
  // first sample strictly after t; linear interpolation inside its segment
  auto it = std::upper_bound(samples.begin(), samples.end(), t,
                             [](double tt, const BandSample& b) { return tt < b.t; });
  const BandSample& b = *it;
  const BandSample& a = *(it - 1);
  const double w = (t - a.t) / (b.t - a.t);
  return SInterval{a.s_lo + w * (b.s_lo - a.s_lo), a.s_hi + w * (b.s_hi - a.s_hi)};
}

}  // namespace ddp::planner
