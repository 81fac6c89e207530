#include "planner/cells/basins.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace ddp::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Slack for the reach test against rounding only: the envelope is an exact outer bound
// (planner/cells/reachability.h), the sub-step dip of speed below zero included.
constexpr double kReachSlack = 1e-9;

void MakeMonotone(const Eigen::VectorXd& lb, const Eigen::VectorXd& ub, Eigen::VectorXd* lbm,
                  Eigen::VectorXd* ubm) {
  const int n = static_cast<int>(lb.size());
  *lbm = lb;
  *ubm = ub;
  // the car never reverses: s_k ≥ lb_j for j ≤ k and s_k ≤ ub_j for j ≥ k
  for (int k = 1; k < n; ++k) (*lbm)[k] = std::max((*lbm)[k], (*lbm)[k - 1]);
  for (int k = n - 2; k >= 0; --k) (*ubm)[k] = std::min((*ubm)[k], (*ubm)[k + 1]);
}

// The corridor of one side of an obstacle (§III): passing before raises the lower bound to
// the pass bound at every constrained step, yielding lowers the upper bound to the yield
// bound (StepIntervals: ±infinity where a step's window misses that side, a no-op here).
void ApplySide(const ObstacleSteps& os, Side side, Eigen::VectorXd* lb, Eigen::VectorXd* ub) {
  for (size_t i = 0; i < os.steps.size(); ++i) {
    const int k = os.steps[i];
    if (side == Side::kBefore) {
      (*lb)[k] = std::max((*lb)[k], os.intervals[i].hi);
    } else {
      (*ub)[k] = std::min((*ub)[k], os.intervals[i].lo);
    }
  }
}

// A corridor is viable when it is non-empty at every step and meets the reach envelope; the
// measured state at step 0 must itself lie inside (it is not a decision variable).
bool Viable(const Eigen::VectorXd& lbm, const Eigen::VectorXd& ubm, double s0,
            const ReachEnvelope& reach) {
  if (s0 < lbm[0] - 1e-9 || s0 > ubm[0] + 1e-9) return false;
  for (int k = 1; k < lbm.size(); ++k) {
    const double lo = std::max(lbm[k], reach.s_min[k] - kReachSlack);
    const double hi = std::min(ubm[k], reach.s_max[k] + kReachSlack);
    if (lo > hi) return false;
  }
  return true;
}

struct Search {
  const std::vector<ObstacleSteps>* sampled;
  std::vector<int> order;  // obstacle indices in branching order
  double s0;
  const ReachEnvelope* reach;
  int cap;
  long node_budget;  // partial assignments left to visit
  BasinSet* out;
  std::vector<Side> decisions;
  Eigen::VectorXd lbm, ubm;  // scratch

  // Remaining subtrees at depth `depth` count as cut once the cap is reached.
  void Recurse(size_t depth, const Eigen::VectorXd& lb, const Eigen::VectorXd& ub) {
    if (node_budget <= 0) {
      // dead ends can make the tree exponential with no basin at its leaves: bound the work
      ++out->cut;
      return;
    }
    --node_budget;
    MakeMonotone(lb, ub, &lbm, &ubm);
    if (!Viable(lbm, ubm, s0, *reach)) return;
    if (depth == order.size()) {
      if (static_cast<int>(out->basins.size()) >= cap) {
        ++out->cut;
        return;
      }
      for (const Basin& b : out->basins) {
        if (b.lb == lbm && b.ub == ubm) return;  // same corridor through another assignment
      }
      out->basins.push_back({lbm, ubm, decisions});
      return;
    }
    if (static_cast<int>(out->basins.size()) >= cap) {
      ++out->cut;
      return;
    }
    const int o = order[depth];
    const ObstacleSteps& os = (*sampled)[o];
    if (os.steps.empty()) {
      // constrains no step of the horizon: either side holds; report "after" and do not branch
      decisions[o] = Side::kAfter;
      Recurse(depth + 1, lb, ub);
      return;
    }
    // yield first: when the cap cuts the search, the corridors kept are the ones that leave
    // room to stop, the safe response a multi-future trunk most often has to keep open
    for (Side side : {Side::kAfter, Side::kBefore}) {
      Eigen::VectorXd lb2 = lb, ub2 = ub;
      ApplySide(os, side, &lb2, &ub2);
      decisions[o] = side;
      Recurse(depth + 1, lb2, ub2);
    }
  }
};

}  // namespace

BasinSet EnumerateBasins(const Future& future, const Horizon& horizon, const EgoState& x0,
                         const Limits& limits, const ReachEnvelope& reach,
                         const BasinOptions& options) {
  std::vector<ObstacleSteps> sampled;
  sampled.reserve(future.obstacles.size());
  for (const StObstacle& o : future.obstacles) sampled.push_back(StepIntervals(o, horizon, limits));

  BasinSet out;
  const Eigen::VectorXd free_lb = Eigen::VectorXd::Constant(horizon.steps + 1, -kInf);
  const Eigen::VectorXd free_ub = Eigen::VectorXd::Constant(horizon.steps + 1, kInf);
  {
    // an obstacle with neither side viable even alone leaves no basin: answer at once rather
    // than after exploring every assignment of the others
    Eigen::VectorXd lbm, ubm;
    for (const ObstacleSteps& os : sampled) {
      if (os.steps.empty()) continue;
      bool any = false;
      for (Side side : {Side::kAfter, Side::kBefore}) {
        Eigen::VectorXd lb = free_lb, ub = free_ub;
        ApplySide(os, side, &lb, &ub);
        MakeMonotone(lb, ub, &lbm, &ubm);
        any = any || Viable(lbm, ubm, x0.s, reach);
      }
      if (!any) return out;
    }
  }
  Search search;
  search.sampled = &sampled;
  search.order.resize(sampled.size());
  std::iota(search.order.begin(), search.order.end(), 0);
  // earliest-constrained obstacles first: their choices prune the most
  std::stable_sort(search.order.begin(), search.order.end(), [&](int a, int b) {
    const int ka = sampled[a].steps.empty() ? horizon.steps + 1 : sampled[a].steps.front();
    const int kb = sampled[b].steps.empty() ? horizon.steps + 1 : sampled[b].steps.front();
    return ka < kb;
  });
  search.s0 = x0.s;
  search.reach = &reach;
  search.cap = options.cap;
  search.node_budget = options.node_budget;
  search.out = &out;
  search.decisions.assign(sampled.size(), Side::kAfter);
  search.Recurse(0, free_lb, free_ub);
  return out;
}

void ClipToReach(const Basin& basin, const ReachEnvelope& reach, Eigen::VectorXd* lb,
                 Eigen::VectorXd* ub) {
  *lb = basin.lb.cwiseMax(reach.s_min);
  *ub = basin.ub.cwiseMin(reach.s_max);
  // the slack of Viable() can leave lb a hair above ub; the profile needs lb ≤ ub
  *lb = lb->cwiseMin(*ub);
}

}  // namespace ddp::planner
