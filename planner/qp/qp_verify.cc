#include "planner/qp/qp_verify.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ddp::planner {

double BranchCost(const BranchTrajectory& b, const Weights& w) {
  const int n = static_cast<int>(b.j.size());
  double c = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double dv = b.v[k] - w.v_ref;
    c += w.w_v * dv * dv + w.w_a * b.a[k] * b.a[k];
  }
  for (int k = 0; k < n; ++k) c += w.w_j * b.j[k] * b.j[k];
  return c - w.w_s * b.s[n];
}

double TreeCost(const MultiFutureQp& problem, const std::vector<BranchTrajectory>& branches) {
  double c = 0.0;
  for (size_t i = 0; i < branches.size(); ++i) {
    c += problem.branches[i].probability * BranchCost(branches[i], problem.weights);
  }
  return c;
}

double MaxViolation(const MultiFutureQp& problem, const std::vector<BranchTrajectory>& branches) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const int n = problem.horizon.steps;
  const double dt = problem.horizon.dt;
  const Limits& lim = problem.limits;
  if (branches.size() != problem.branches.size()) return kInf;
  double worst = 0.0;
  auto over = [&worst](double value, double lo, double hi) {
    worst = std::max({worst, lo - value, value - hi});
  };
  for (size_t i = 0; i < branches.size(); ++i) {
    const BranchTrajectory& b = branches[i];
    if (b.s.size() != n + 1 || b.v.size() != n + 1 || b.a.size() != n + 1 || b.j.size() != n) {
      return kInf;
    }
    // std::max passes over NaN: a NaN entry would otherwise break no test below
    if (!b.s.allFinite() || !b.v.allFinite() || !b.a.allFinite() || !b.j.allFinite()) return kInf;
    worst = std::max({worst, std::abs(b.s[0] - problem.initial.s),
                      std::abs(b.v[0] - problem.initial.v), std::abs(b.a[0] - problem.initial.a)});
    for (int k = 0; k < n; ++k) {
      const double j = b.j[k];
      const EgoState next = JerkStep(b.At(k), j, dt);
      worst = std::max({worst, std::abs(b.s[k + 1] - next.s), std::abs(b.v[k + 1] - next.v),
                        std::abs(b.a[k + 1] - next.a)});
      over(j, lim.j_min, lim.j_max);
    }
    for (int k = 1; k <= n; ++k) {
      over(b.s[k], problem.branches[i].lb[k], problem.branches[i].ub[k]);
      over(b.v[k], 0.0, lim.v_max);
      over(b.a[k], lim.a_min, lim.a_max);
    }
    if (!std::isfinite(worst)) return kInf;
    // trunk: identical states over 0..d and jerks over 0..d−1
    const BranchTrajectory& r = branches[0];
    for (int k = 0; k <= problem.decision_step; ++k) {
      worst = std::max(
          {worst, std::abs(b.s[k] - r.s[k]), std::abs(b.v[k] - r.v[k]), std::abs(b.a[k] - r.a[k])});
      if (k < problem.decision_step) worst = std::max(worst, std::abs(b.j[k] - r.j[k]));
    }
  }
  return worst;
}

void FinishVerified(const MultiFutureQp& problem, QpStatus otherwise, QpSolution* solution) {
  if (MaxViolation(problem, solution->branches) > kQpFeasibilityTol) {
    solution->status = otherwise;
    solution->branches.clear();
    return;
  }
  solution->status = QpStatus::kOptimal;
  solution->cost = TreeCost(problem, solution->branches);
}

const char* ToString(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kIterationLimit:
      return "iteration_limit";
    case QpStatus::kNumericalError:
      return "numerical_error";
  }
  return "unknown";
}

}  // namespace ddp::planner
