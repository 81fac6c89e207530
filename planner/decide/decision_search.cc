#include "planner/decide/decision_search.h"

#include <algorithm>
#include <utility>

namespace ddp::planner {

namespace {

// A non-optimal status (iteration limit, numerical trouble) is no plan: treat it as infeasible.
bool SolveAt(QpSolver& solver, MultiFutureQp& qp, int d, QpSolution* out, int* solves) {
  qp.decision_step = d;
  *out = solver.Solve(qp);
  ++*solves;
  return out->status == QpStatus::kOptimal;
}

}  // namespace

DecisionResult SearchDecisionStep(QpSolver& solver, MultiFutureQp qp, int d_min, int d_max) {
  DecisionResult r;
  d_max = std::clamp(d_max, 0, qp.horizon.steps);
  d_min = std::clamp(d_min, 0, d_max);
  QpSolution sol;
  if (SolveAt(solver, qp, d_max, &sol, &r.qp_solves)) {
    r.feasible = true;
    r.decision_step = d_max;
    r.solution = std::move(sol);
    return r;
  }
  if (d_min == d_max) return r;
  QpSolution best;
  if (!SolveAt(solver, qp, d_min, &best, &r.qp_solves)) return r;
  // invariant: lo feasible (solution in best), hi infeasible
  int lo = d_min, hi = d_max;
  while (hi - lo > 1) {
    const int mid = lo + (hi - lo) / 2;
    if (SolveAt(solver, qp, mid, &sol, &r.qp_solves)) {
      lo = mid;
      best = std::move(sol);
    } else {
      hi = mid;
    }
  }
  r.feasible = true;
  r.decision_step = lo;
  r.solution = std::move(best);
  return r;
}

DecisionResult FixedDecisionStep(QpSolver& solver, MultiFutureQp qp, int d) {
  DecisionResult r;
  d = std::clamp(d, 0, qp.horizon.steps);
  r.feasible = SolveAt(solver, qp, d, &r.solution, &r.qp_solves);
  r.decision_step = d;
  return r;
}

}  // namespace ddp::planner
