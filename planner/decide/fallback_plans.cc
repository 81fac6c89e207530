#include "planner/decide/fallback_plans.h"

#include <algorithm>
#include <vector>

#include "planner/cells/trajectory_sides.h"

namespace ddp::planner {

namespace {

void Step(double dt, double j, double* s, double* v, double* a) {
  const EgoState next = JerkStep({*s, *v, *a}, j, dt);
  *s = next.s;
  *v = next.v;
  *a = next.a;
}

}  // namespace

BranchTrajectory ShiftOneStep(const BranchTrajectory& branch, const Horizon& horizon,
                              const Limits& limits) {
  const int n = horizon.steps;
  const double dt = horizon.dt;
  // every entry is overwritten below
  BranchTrajectory out = BranchTrajectory::Starting(EgoState{}, n);
  out.s.head(n) = branch.s.tail(n);
  out.v.head(n) = branch.v.tail(n);
  out.a.head(n) = branch.a.tail(n);
  out.j.head(n - 1) = branch.j.tail(n - 1);
  double s = out.s[n - 1], v = out.v[n - 1], a = out.a[n - 1];
  double j = std::clamp(-a / dt, limits.j_min, limits.j_max);
  // never let the appended step reverse: if the speed would go negative, brake less
  if (JerkStep({s, v, a}, j, dt).v < 0) j = std::min(limits.j_max, -2 * (v + a * dt) / (dt * dt));
  // nor speed past v_max (issue #12 property run: v_N = 3.00208 > v_max = 3 after a plan that
  // ended at v_max with a > 0): end the step at v_max instead, or, for a plan already above
  // it (a start outside the limits), at no more than its own speed
  const double v_cap = std::max(limits.v_max, v);
  if (JerkStep({s, v, a}, j, dt).v > v_cap) {
    j = std::max(limits.j_min, 2 * (v_cap - v - a * dt) / (dt * dt));
  }
  Step(dt, j, &s, &v, &a);
  out.j[n - 1] = j;
  out.s[n] = s;
  out.v[n] = std::max(v, 0.0);
  out.a[n] = a;
  return out;
}

BranchTrajectory EmergencyStop(const EgoState& x0, const Horizon& horizon, const Limits& limits) {
  const int n = horizon.steps;
  const double dt = horizon.dt;
  BranchTrajectory out = BranchTrajectory::Starting(x0, n);
  double s = x0.s, v = std::max(x0.v, 0.0), a = x0.a;
  // At rest only with a = 0. At rest with a < 0 (the car finishing its stop; issue #12:
  // {"v": 0, "a": -2}) the dynamics would take v below 0 at once, so step 0 → 1 is the one
  // rest step (v = a = 0 there, below). Treating it as already stopped instead ramped a up at
  // j_max and held v = 0 with a < 0 for a second step.
  bool stopped = v <= 0.0 && a == 0.0;
  for (int k = 0; k < n; ++k) {
    double j = 0.0;
    if (stopped) {
      // at rest: drive a to zero and stay
      j = std::clamp(-a / dt, limits.j_min, limits.j_max);
      a += j * dt;
      if (std::abs(a) < 1e-12) a = 0.0;
      v = 0.0;
    } else {
      // ease off when the speed left is what ramping a back to 0 at j_max consumes
      const double ease = a < 0 ? a * a / (2 * limits.j_max) : 0.0;
      const double a_target = (v <= ease) ? 0.0 : limits.a_min;
      j = std::clamp((a_target - a) / dt, limits.j_min, limits.j_max);
      double s2 = s, v2 = v, a2 = a;
      Step(dt, j, &s2, &v2, &a2);
      if (v2 <= 0.0) {
        // comes to rest inside this step: stop exactly at v = 0 (documented exception)
        const double t_stop = (a < 0) ? std::min(dt, -v / a) : dt;
        s += v * t_stop / 2;
        v = 0.0;
        a = 0.0;
        j = 0.0;
        stopped = true;
      } else {
        s = s2;
        v = v2;
        a = a2;
      }
    }
    out.j[k] = j;
    out.s[k + 1] = s;
    out.v[k + 1] = v;
    out.a[k + 1] = a;
  }
  return out;
}

std::optional<BranchTrajectory> ShiftedBackup(const Plan& previous, const PlanningProblem& problem,
                                              const Future& revealed, const EgoFrame& frame) {
  if (previous.status == PlanStatus::kEmergency ||
      previous.horizon.steps != problem.horizon.steps ||
      previous.horizon.dt != problem.horizon.dt) {
    return std::nullopt;
  }
  std::vector<const PlanBranch*> order;
  for (const PlanBranch& b : previous.branches) {
    if (!b.dropped) order.push_back(&b);
  }
  std::stable_sort(order.begin(), order.end(), [&](const PlanBranch* a, const PlanBranch* b) {
    const bool ra = a->future == revealed.name, rb = b->future == revealed.name;
    if (ra != rb) return ra;
    return a->probability > b->probability;
  });
  for (const PlanBranch* b : order) {
    BranchTrajectory shifted = ShiftOneStep(b->trajectory, problem.horizon, problem.limits);
    BranchTrajectory in_frame = shifted;  // revealed is in the ego frame, the plan on the path
    frame.ToEgo(&in_frame);
    const std::vector<Side> sides =
        ClassifySides(in_frame, revealed, problem.horizon, problem.limits);
    if (std::find(sides.begin(), sides.end(), Side::kNone) == sides.end()) return shifted;
  }
  return std::nullopt;
}

}  // namespace ddp::planner
