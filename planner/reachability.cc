#include "planner/reachability.h"

#include <algorithm>

namespace ddp::planner {

namespace {

// One extreme profile: jerk `j` drives a toward `a_lim`; v is clipped into [0, v_cap].
// Integration per step is exact for constant jerk, so the clipped speed is an upper (or lower)
// envelope of every admissible speed at every step, and so is its integral for s.
Eigen::VectorXd Extreme(const Horizon& h, const EgoState& x0, double j, double a_lim, double v_cap,
                        bool upper) {
  const double dt = h.dt;
  Eigen::VectorXd s(h.steps + 1);
  double sk = x0.s, vk = x0.v, ak = x0.a;
  s[0] = sk;
  for (int k = 0; k < h.steps; ++k) {
    // jerk toward the limit, without overshooting it within the step
    double jk = j;
    if ((upper && ak + jk * dt > a_lim) || (!upper && ak + jk * dt < a_lim)) jk = (a_lim - ak) / dt;
    if ((upper && jk < 0 && ak <= a_lim) || (!upper && jk > 0 && ak >= a_lim)) jk = 0.0;
    double s_next = sk + vk * dt + ak * dt * dt / 2 + jk * dt * dt * dt / 6;
    double v_next = vk + ak * dt + jk * dt * dt / 2;
    const double a_next = ak + jk * dt;
    if (upper) {
      // admissible speeds at steps are <= v_cap, so clipping keeps an upper envelope
      if (v_next > v_cap) v_next = v_cap;
    } else {
      // admissible speeds at steps are >= 0; s at steps is non-decreasing up to the sub-step
      // dip the discrete constraints allow (at most J·dt³/12 per step, documented in basins)
      if (v_next < 0.0) v_next = 0.0;
      s_next = std::max(s_next, sk);
    }
    sk = s_next;
    vk = v_next;
    ak = a_next;
    s[k + 1] = sk;
  }
  return s;
}

}  // namespace

ReachEnvelope ComputeReachEnvelope(const Horizon& horizon, const EgoState& x0,
                                   const Limits& limits) {
  const double v_cap = std::max(x0.v, limits.v_max);
  ReachEnvelope env;
  env.s_max = Extreme(horizon, x0, limits.j_max, std::max(limits.a_max, x0.a), v_cap, true);
  env.s_min = Extreme(horizon, x0, limits.j_min, std::min(limits.a_min, x0.a), v_cap, false);
  return env;
}

}  // namespace ddp::planner
