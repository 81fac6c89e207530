#include "planner/cells/obstacle_steps.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace ddp::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// steps land on k·dt and band samples often do too: times this close count as equal
constexpr double kTimeEps = 1e-9;

// min s_lo and max s_hi of the band over [a, b], a ≤ b inside its span: the band is linear
// between samples, so the extremes are at a, b or a sample strictly inside.
SInterval Extremes(const StObstacle& o, double a, double b) {
  const std::optional<SInterval> at_a = o.BlockedAt(a);
  const std::optional<SInterval> at_b = o.BlockedAt(b);
  SInterval out{kInf, -kInf};
  for (const std::optional<SInterval>& iv : {at_a, at_b}) {
    if (!iv) continue;  // unreachable for a, b in the span; kept total for safety
    out.lo = std::min(out.lo, iv->lo);
    out.hi = std::max(out.hi, iv->hi);
  }
  auto it = std::upper_bound(o.samples.begin(), o.samples.end(), a,
                             [](double t, const BandSample& s) { return t < s.t; });
  for (; it != o.samples.end() && it->t < b; ++it) {
    out.lo = std::min(out.lo, it->s_lo);
    out.hi = std::max(out.hi, it->s_hi);
  }
  return out;
}

}  // namespace

double SubStepRollback(const Horizon& horizon, const Limits& limits) {
  const double dt = horizon.dt;
  return std::max(limits.j_max, 0.0) * dt * dt * dt / 12;
}

ObstacleSteps StepIntervals(const StObstacle& obstacle, const Horizon& horizon,
                            const Limits& limits) {
  ObstacleSteps out;
  if (obstacle.samples.empty()) return out;
  const double dt = horizon.dt;
  const int n = horizon.steps;
  const double t0 = obstacle.t_begin(), t1 = obstacle.t_end();
  const double delta = SubStepRollback(horizon, limits);
  // the steps whose windows can meet [t0, t1]; clamp in double before converting: a span
  // like t1 = 1e10 ("forever") must not overflow
  const double nd = n;
  const int k_first = static_cast<int>(std::clamp(std::floor(t0 / dt + kTimeEps), 0.0, nd + 1));
  const int k_last = static_cast<int>(std::clamp(std::ceil(t1 / dt - kTimeEps) + 1, -1.0, nd));
  for (int k = k_first; k <= k_last; ++k) {
    const double tk = k * dt;
    SInterval iv{kInf, -kInf};
    // yield window (t_{k−1}, t_k]; at k = 0 the instant t_0 (the past is not planned)
    const double ya = k == 0 ? tk : (k - 1) * dt;
    const bool yield_meets =
        (k == 0 ? t1 >= tk - kTimeEps : t1 > ya + kTimeEps) && t0 <= tk + kTimeEps;
    if (yield_meets) {
      iv.lo = Extremes(obstacle, std::max(ya, t0), std::min(tk, t1)).lo - delta;
    }
    // pass window [t_k, t_{k+1}); at k = N the instant t_N (nothing beyond the horizon)
    const double pb = k == n ? tk : (k + 1) * dt;
    const bool pass_meets =
        (k == n ? t0 <= tk + kTimeEps : t0 < pb - kTimeEps) && t1 >= tk - kTimeEps;
    if (pass_meets) {
      iv.hi = Extremes(obstacle, std::max(tk, t0), std::min(pb, t1)).hi + delta;
    }
    if (!yield_meets && !pass_meets) continue;
    out.steps.push_back(k);
    out.intervals.push_back(iv);
  }
  return out;
}

}  // namespace ddp::planner
