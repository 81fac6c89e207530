#include "planner/cells/approx_profile.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace ddp::planner {

namespace {

enum class Bound { kLower, kUpper };

Bound Other(Bound b) { return b == Bound::kLower ? Bound::kUpper : Bound::kLower; }

// One pending call of Algorithm 2 or 3 on the index range [i0, ie] of the padded bounds,
// from (i0, y0) to (ie, ye); the paper's recursion, kept on an explicit stack.
struct Split {
  int i0;
  int ie;
  double y0;
  double ye;
  Bound bound;     // which algorithm: kLower = Algorithm 2, kUpper = Algorithm 3
  bool new_split;  // the paper's flag: the other bound has not checked this proposal yet
};

void RequireFinite(const Eigen::VectorXd& v, const char* name) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      throw std::invalid_argument(std::string(name) + "[" + std::to_string(i) + "] is not finite");
    }
  }
}

}  // namespace

std::optional<ApproxProfile> ApproximateProfile(const Eigen::VectorXd& lb,
                                                const Eigen::VectorXd& ub, double s0) {
  if (lb.size() != ub.size()) {
    throw std::invalid_argument("lb and ub differ in size (" + std::to_string(lb.size()) + " vs " +
                                std::to_string(ub.size()) + ")");
  }
  if (lb.size() < 2) {
    throw std::invalid_argument("lb needs N+1 >= 2 entries, got " + std::to_string(lb.size()));
  }
  RequireFinite(lb, "lb");
  RequireFinite(ub, "ub");
  if (!std::isfinite(s0)) throw std::invalid_argument("s0 is not finite");

  const int n = static_cast<int>(lb.size()) - 1;
  // Algorithm 1: the largest safety margin, over the checked steps 1..N only
  double margin = (ub[1] - lb[1]) / 2.0;
  for (int k = 2; k <= n; ++k) margin = std::min(margin, (ub[k] - lb[k]) / 2.0);
  if (margin < 0.0) return std::nullopt;
  // padded bounds, evaluated on the fly instead of stored: lb + margin and ub − margin
  const auto padded = [&](Bound b, int k) {
    return b == Bound::kLower ? lb[k] + margin : ub[k] - margin;
  };

  ApproxProfile out;
  out.margin = margin;
  out.s.resize(n + 1);
  double* s = out.s.data();

  // Algorithm 1: pt_T = padded upper bound at T (maximises travel); start with lower_split
  std::vector<Split> stack;
  stack.reserve(n + 1);  // pending ranges are disjoint and at least one step long
  stack.push_back({0, n, s0, padded(Bound::kUpper, n), Bound::kLower, true});

  while (!stack.empty()) {
    const Split task = stack.back();
    stack.pop_back();
    // proposal ← linear_interp(pt_0, pt_E); written in place, later sub-ranges overwrite it.
    // Only interior steps are checked: the end points are split points on a padded bound (or
    // the fixed start), so the split index is strictly interior and every range shrinks.
    s[task.i0] = task.y0;
    s[task.ie] = task.ye;
    const double slope = (task.ye - task.y0) / static_cast<double>(task.ie - task.i0);
    for (int k = task.i0 + 1; k < task.ie; ++k) s[k] = task.y0 + slope * (k - task.i0);

    // Algorithm 2 checks lb; with new_split it hands the same proposal to Algorithm 3
    // (new_split = False), which checks ub, and vice versa: both bounds see every segment.
    Bound check = task.bound;
    const int checks = task.new_split ? 2 : 1;
    for (int c = 0; c < checks; ++c, check = Other(check)) {
      // diff ← proposal − lb (Algorithm 2) or ub − proposal (Algorithm 3); s_id ← argmin diff
      int s_id = -1;
      double worst = 0.0;
      for (int k = task.i0 + 1; k < task.ie; ++k) {
        const double diff =
            check == Bound::kLower ? s[k] - padded(check, k) : padded(check, k) - s[k];
        if (diff < worst) {
          worst = diff;
          s_id = k;
        }
      }
      if (s_id < 0) continue;  // no violation of this bound
      // split at the largest violation, the point on the violated bound; each half goes to
      // the other algorithm with new_split = True. Push the second half first (LIFO order).
      const double y_split = padded(check, s_id);
      const Bound next = Other(check);
      stack.push_back({s_id, task.ie, y_split, task.ye, next, true});
      stack.push_back({task.i0, s_id, task.y0, y_split, next, true});
      break;
    }
  }
  return out;
}

}  // namespace ddp::planner
