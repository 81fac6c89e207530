#include "planner/decide/failsafe.h"

#include <algorithm>
#include <cmath>

#include "planner/decide/fallback_plans.h"

namespace ddp::planner {

OccupancySet::OccupancySet(const std::vector<StObstacle>& obstacles, const Horizon& horizon,
                           const Limits& limits) {
  steps_.reserve(obstacles.size());
  for (const StObstacle& o : obstacles) steps_.push_back(StepIntervals(o, horizon, limits));
}

bool OccupancySet::Avoids(const BranchTrajectory& trajectory) const {
  constexpr double kTol = 1e-4;  // FORMATS.md §2, as ClassifySides
  for (const ObstacleSteps& os : steps_) {
    bool before = true, after = true;
    for (size_t i = 0; i < os.steps.size() && (before || after); ++i) {
      const double s = trajectory.s[os.steps[i]];
      before = before && s >= os.intervals[i].hi - kTol;
      after = after && s <= os.intervals[i].lo + kTol;
    }
    if (!before && !after) return false;
  }
  return true;
}

BranchTrajectory StopFrom(const BranchTrajectory& branch, int k, const Horizon& horizon,
                          const Limits& limits) {
  const int n = horizon.steps;
  BranchTrajectory out = branch;
  if (k >= n) return out;
  const BranchTrajectory stop = EmergencyStop(branch.At(k), {horizon.dt, n - k}, limits);
  out.s.tail(n - k + 1) = stop.s;
  out.v.tail(n - k + 1) = stop.v;
  out.a.tail(n - k + 1) = stop.a;
  out.j.tail(n - k) = stop.j;
  return out;
}

std::optional<Failsafe> FindFailsafe(const Plan& plan, int follow, int committed,
                                     const OccupancySet& set, const Limits& limits) {
  const int n = plan.horizon.steps;
  committed = std::clamp(committed, 0, n);
  const BranchTrajectory& followed = plan.branches[follow].trajectory;
  // the followed branch first, then every other one that drives the committed steps as it does
  std::vector<int> order{follow};
  for (int b = 0; b < static_cast<int>(plan.branches.size()); ++b) {
    const PlanBranch& pb = plan.branches[b];
    if (b == follow || pb.dropped) continue;
    bool same = true;
    for (int k = 0; k <= committed && same; ++k) {
      same = std::abs(pb.trajectory.s[k] - followed.s[k]) <= 1e-9 &&
             std::abs(pb.trajectory.v[k] - followed.v[k]) <= 1e-9;
    }
    if (same) order.push_back(b);
  }
  for (int k = committed; k <= n; ++k) {
    for (int b : order) {
      BranchTrajectory stop = StopFrom(plan.branches[b].trajectory, k, plan.horizon, limits);
      if (set.Avoids(stop)) return Failsafe{std::move(stop), b, k};
    }
  }
  return std::nullopt;
}

}  // namespace ddp::planner
