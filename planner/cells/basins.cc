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

  // One node of the depth-first search: a partial assignment of the first `depth` obstacles
  // in `order`, its corridor, and which side of obstacle order[depth] to try next.
  struct Node {
    size_t depth;
    Eigen::VectorXd lb, ub;
    int next_side = 0;
  };

  // Visits a node: true when it is to be expanded. Remaining subtrees count as cut once the
  // cap or the node budget is reached.
  bool Visit(size_t depth, const Eigen::VectorXd& lb, const Eigen::VectorXd& ub) {
    if (node_budget <= 0) {
      // dead ends can make the tree exponential with no basin at its leaves: bound the work
      ++out->cut;
      return false;
    }
    --node_budget;
    MakeMonotone(lb, ub, &lbm, &ubm);
    if (!Viable(lbm, ubm, s0, *reach)) return false;
    if (depth == order.size()) {
      if (static_cast<int>(out->basins.size()) >= cap) {
        ++out->cut;
        return false;
      }
      for (const Basin& b : out->basins) {
        if (b.lb == lbm && b.ub == ubm) return false;  // same corridor, another assignment
      }
      out->basins.push_back({lbm, ubm, decisions});
      return false;
    }
    if (static_cast<int>(out->basins.size()) >= cap) {
      ++out->cut;
      return false;
    }
    return true;
  }

  // Depth-first from the root corridor, with an explicit stack: the depth is the number of
  // branched obstacles (up to kMaxObstaclesTotal for `conservative`), too deep for recursion
  // on a thread's stack, sanitizer builds included.
  void Run(const Eigen::VectorXd& root_lb, const Eigen::VectorXd& root_ub) {
    std::vector<Node> stack;
    if (Visit(0, root_lb, root_ub)) stack.push_back({0, root_lb, root_ub});
    while (!stack.empty()) {
      Node& top = stack.back();
      // yield first: when the cap cuts the search, the corridors kept are the ones that leave
      // room to stop, the safe response a multi-future trunk most often has to keep open
      if (top.next_side == 2) {
        stack.pop_back();
        continue;
      }
      const Side side = top.next_side++ == 0 ? Side::kAfter : Side::kBefore;
      const int o = order[top.depth];
      Node child{top.depth + 1, top.lb, top.ub};
      ApplySide((*sampled)[o], side, &child.lb, &child.ub);
      decisions[o] = side;
      if (Visit(child.depth, child.lb, child.ub)) stack.push_back(std::move(child));
    }
  }
};

}  // namespace

BasinSet EnumerateBasins(const Future& future, const Horizon& horizon, const EgoState& x0,
                         const Limits& limits, const ReachEnvelope& reach,
                         const BasinOptions& options) {
  BasinSet out;
  const Eigen::VectorXd free_lb = Eigen::VectorXd::Constant(horizon.steps + 1, -kInf);
  const Eigen::VectorXd free_ub = Eigen::VectorXd::Constant(horizon.steps + 1, kInf);
  // Before the search, every obstacle whose side is already decided is taken out of it, so
  // that irrelevant obstacles never cost node budget or depth (issue #12: 20,000 copies of an
  // obstacle beyond the horizon used the whole budget and left a free road without a basin):
  //  - one that constrains no step of the horizon (entirely before t = 0 or after t_N):
  //    either side holds; "after" is reported;
  //  - one with a single side viable on its own (entirely behind the ego's reach: only
  //    "before"; entirely beyond it: only "after"; or any other reason): adding obstacles
  //    only shrinks a corridor, so no assignment can take the other side. Its side is applied
  //    to the root corridor, which gives exactly the corridors branching on it would;
  //  - one with neither side viable leaves no basin at all: answer at once.
  // Only obstacles with both sides viable are branched on, and only their samples are kept.
  std::vector<Side> decisions(future.obstacles.size(), Side::kAfter);
  Eigen::VectorXd root_lb = free_lb, root_ub = free_ub;
  std::vector<ObstacleSteps> sampled;  // of the branched obstacles
  std::vector<int> branched;           // their indices in future.obstacles
  {
    Eigen::VectorXd lb, ub, lbm, ubm;
    for (size_t i = 0; i < future.obstacles.size(); ++i) {
      ObstacleSteps os = StepIntervals(future.obstacles[i], horizon, limits);
      if (os.steps.empty()) continue;
      bool viable[2] = {false, false};
      const Side sides[2] = {Side::kAfter, Side::kBefore};
      for (int c = 0; c < 2; ++c) {
        lb = free_lb;
        ub = free_ub;
        ApplySide(os, sides[c], &lb, &ub);
        MakeMonotone(lb, ub, &lbm, &ubm);
        viable[c] = Viable(lbm, ubm, x0.s, reach);
      }
      if (!viable[0] && !viable[1]) return out;
      if (viable[0] && viable[1]) {
        branched.push_back(static_cast<int>(i));
        sampled.push_back(std::move(os));
        continue;
      }
      decisions[i] = viable[0] ? Side::kAfter : Side::kBefore;
      ApplySide(os, decisions[i], &root_lb, &root_ub);
    }
  }
  Search search;
  search.sampled = &sampled;
  search.order.resize(sampled.size());
  std::iota(search.order.begin(), search.order.end(), 0);
  // earliest-constrained obstacles first: their choices prune the most
  std::stable_sort(search.order.begin(), search.order.end(), [&](int a, int b) {
    return sampled[a].steps.front() < sampled[b].steps.front();
  });
  search.s0 = x0.s;
  search.reach = &reach;
  search.cap = options.cap;
  search.node_budget = options.node_budget;
  search.out = &out;
  search.decisions.assign(sampled.size(), Side::kAfter);
  search.Run(root_lb, root_ub);
  // decisions of the branched obstacles back into input order, beside the decided ones
  for (Basin& b : out.basins) {
    std::vector<Side> all = decisions;
    for (size_t k = 0; k < branched.size(); ++k) all[branched[k]] = b.decisions[k];
    b.decisions = std::move(all);
  }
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
