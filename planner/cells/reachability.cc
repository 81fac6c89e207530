#include "planner/cells/reachability.h"

#include <algorithm>

#include "planner/core/trajectory.h"

namespace ddp::planner {

namespace {

// One extreme profile: jerk `j` drives a toward `a_lim`; v is clipped into [0, v_cap].
// Integration per step is exact for constant jerk, and each step's increment
// Δs = v_k dt + dt²(a_k/3 + a_{k+1}/6) is monotone in (v_k, a_k, a_{k+1}), which the extreme
// profile bounds pointwise; so its s is an envelope of every admissible trajectory's.
Eigen::VectorXd Extreme(const Horizon& h, const EgoState& x0, double j, double a_lim, double v_cap,
                        double j_max, bool upper) {
  const double dt = h.dt;
  // with v ≥ 0 at both ends of a step and jerk ≤ j_max, travel within the step is at least
  // −j_max·dt³/12 (the speed may dip below zero between steps: v_k = 0, a_k = −j_max·dt/2)
  const double min_step = -j_max * dt * dt * dt / 12;
  Eigen::VectorXd s(h.steps + 1);
  double sk = x0.s, vk = x0.v, ak = x0.a;
  s[0] = sk;
  for (int k = 0; k < h.steps; ++k) {
    // jerk toward the limit, without overshooting it within the step
    double jk = j;
    if ((upper && ak + jk * dt > a_lim) || (!upper && ak + jk * dt < a_lim)) jk = (a_lim - ak) / dt;
    if ((upper && jk < 0 && ak <= a_lim) || (!upper && jk > 0 && ak >= a_lim)) jk = 0.0;
    const EgoState next = JerkStep({sk, vk, ak}, jk, dt);
    double s_next = next.s;
    double v_next = next.v;
    const double a_next = next.a;
    if (upper) {
      // admissible speeds at steps are <= v_cap, so clipping keeps an upper envelope
      if (v_next > v_cap) v_next = v_cap;
    } else {
      // admissible speeds at steps are >= 0; both bounds on the step's travel are valid
      if (v_next < 0.0) v_next = 0.0;
      s_next = std::max(s_next, sk + min_step);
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
  env.s_max =
      Extreme(horizon, x0, limits.j_max, std::max(limits.a_max, x0.a), v_cap, limits.j_max, true);
  env.s_min =
      Extreme(horizon, x0, limits.j_min, std::min(limits.a_min, x0.a), v_cap, limits.j_max, false);
  return env;
}

}  // namespace ddp::planner
