#pragma once

/// @file
/// The solver seam for the multi-future QP. It knows no backend: backends (tree_ipm, the fast
/// default; ipopt, the reference) add themselves to the registry in qp_registry.h, and
/// everything above this interface is backend-agnostic.

#include <string>

#include "planner/qp/multi_future_qp.h"

namespace ddp::planner {

/// Solves MultiFutureQp instances. Implementations are not thread-safe (they may keep
/// workspaces and warm starts between calls); use one per thread.
class QpSolver {
 public:
  virtual ~QpSolver() = default;
  /// Backend name as used on command lines and in benchmark names ("ipopt", ...).
  virtual std::string name() const = 0;
  /// Solves the QP. Never reports kOptimal for a trajectory that breaks a bound or the
  /// dynamics by more than 1e-6 (checked against the problem, not the solver's view).
  virtual QpSolution Solve(const MultiFutureQp& problem) = 0;
};

/// Throws std::invalid_argument naming the field when `problem` breaks MultiFutureQp's
/// invariants (steps ≥ 1, dt > 0, 0 ≤ decision_step ≤ steps, branches non-empty,
/// probabilities > 0 summing to 1 within kProbabilitySumTolerance
/// (planner/core/problem_validation.h), lb/ub of size steps+1, no NaN, finite initial state,
/// limits and weights). Inverted bounds are not malformed: they are infeasible.
void ValidateQp(const MultiFutureQp& problem);

}  // namespace ddp::planner
