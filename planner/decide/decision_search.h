#pragma once

/// @file
/// Choosing the decision step d, the end of the shared trunk (paper §III-B, §IV-A). In
/// `search` mode: the largest d up to the reveal step for which the multi-future QP is
/// feasible. Feasibility can only be lost as d grows (a longer trunk adds constraints), so a
/// binary search is exact; the paper skipped it for speed, we do it. `fixed` mode locks
/// exactly the given step (the paper's tunable look-ahead).

#include "planner/qp/multi_future_qp.h"
#include "planner/qp/qp_solver.h"

namespace ddp::planner {

struct DecisionResult {
  bool feasible = false;
  int decision_step = 0;
  QpSolution solution;  ///< at decision_step, when feasible
  int qp_solves = 0;
};

/// Largest feasible d in [d_min, d_max] (qp.decision_step is ignored). Tries d_max first
/// (often feasible: one solve), then d_min (infeasible there means none in the range: the
/// caller passes the best d found so far, so a problem that cannot beat it costs two solves),
/// then bisects.
DecisionResult SearchDecisionStep(QpSolver& solver, MultiFutureQp qp, int d_min, int d_max);

/// Solves at exactly d.
DecisionResult FixedDecisionStep(QpSolver& solver, MultiFutureQp qp, int d);

}  // namespace ddp::planner
