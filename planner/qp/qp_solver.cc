#include "planner/qp/qp_solver.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "planner/core/finite.h"
#include "planner/core/problem_validation.h"

namespace ddp::planner {

void ValidateQp(const MultiFutureQp& problem) {
  const int n = problem.horizon.steps;
  if (n < 1) throw std::invalid_argument("horizon.steps must be at least 1");
  RequireFinite(problem.horizon.dt, "horizon.dt");
  if (problem.horizon.dt <= 0.0) throw std::invalid_argument("horizon.dt must be positive");
  if (problem.decision_step < 0 || problem.decision_step > n) {
    throw std::invalid_argument("decision_step must lie in 0..steps");
  }
  if (problem.branches.empty()) throw std::invalid_argument("branches must not be empty");
  RequireFinite(problem.initial.s, "initial.s");
  RequireFinite(problem.initial.v, "initial.v");
  RequireFinite(problem.initial.a, "initial.a");
  const Limits& l = problem.limits;
  RequireFinite(l.v_max, "limits.v_max");
  RequireFinite(l.a_min, "limits.a_min");
  RequireFinite(l.a_max, "limits.a_max");
  RequireFinite(l.j_min, "limits.j_min");
  RequireFinite(l.j_max, "limits.j_max");
  const Weights& w = problem.weights;
  RequireFinite(w.v_ref, "weights.v_ref");
  RequireFinite(w.w_v, "weights.w_v");
  RequireFinite(w.w_a, "weights.w_a");
  RequireFinite(w.w_j, "weights.w_j");
  RequireFinite(w.w_s, "weights.w_s");
  if (w.w_v < 0.0 || w.w_a < 0.0 || w.w_j < 0.0) {
    throw std::invalid_argument("weights.w_v, w_a and w_j must be non-negative");
  }
  double total = 0.0;
  for (size_t i = 0; i < problem.branches.size(); ++i) {
    const QpBranch& b = problem.branches[i];
    const std::string field = "branches[" + std::to_string(i) + "]";
    RequireFinite(b.probability, field + ".probability");
    if (b.probability <= 0.0) throw std::invalid_argument(field + ".probability must be > 0");
    total += b.probability;
    if (b.lb.size() != n + 1) throw std::invalid_argument(field + ".lb must have steps+1 values");
    if (b.ub.size() != n + 1) throw std::invalid_argument(field + ".ub must have steps+1 values");
    for (int k = 0; k <= n; ++k) {
      if (std::isnan(b.lb[k])) throw std::invalid_argument(field + ".lb must not be NaN");
      if (std::isnan(b.ub[k])) throw std::invalid_argument(field + ".ub must not be NaN");
    }
  }
  if (std::abs(total - 1.0) > kProbabilitySumTolerance) {
    throw std::invalid_argument("branches[].probability must sum to 1");
  }
}

}  // namespace ddp::planner
