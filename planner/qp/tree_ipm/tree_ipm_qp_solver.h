#pragma once

/// @file
/// Fast backend of the multi-future QP: a primal-dual interior-point method (Mehrotra
/// predictor–corrector) whose Newton step is a Riccati recursion over the scenario tree,
/// O(nodes) per iteration with 3×3 blocks. Infeasibility is decided by an exact l1 elastic
/// formulation: every bound gets a slack with a large linear penalty, so the method always
/// converges, and the problem is infeasible exactly when the optimum still needs slack.

#include <memory>
#include <string>

#include "planner/qp/qp_solver.h"

namespace ddp::planner {

/// Tuning of TreeIpmQpSolver; the defaults are what the tests and benchmarks use.
struct TreeIpmOptions {
  /// l1 penalty per unit of bound violation (cost units per m, m/s, m/s² or m/s³). Exact
  /// (the elastic optimum is the QP optimum) while it exceeds every KKT multiplier.
  double penalty = 1e6;
  /// Stop when the mean complementarity falls below this (raised where the multipliers are
  /// so large that double precision cannot reach it) and the residuals below tolerance.
  double mu_tolerance = 1e-12;
  /// Stop when the reduced gradient (the dual residual after eliminating the dynamics),
  /// relative to the largest multiplier (at least 1), falls below this in the max norm; after
  /// a few iterations that met every other test, 1000 times this is accepted (roundoff in the
  /// dual steps of active bounds can keep it above). QpSolution::dual_residual says which.
  double dual_tolerance = 1e-8;
  /// Iterations before the solver gives up with kIterationLimit.
  int max_iterations = 100;
  /// Widest vectors (in doubles) the per-bound passes may use: 8 takes AVX-512F where the
  /// CPU has it, 2 forces the baseline (tree_ipm_bounds.h). Both give bit-identical
  /// results, so this only changes speed.
  int max_vector_lanes = 8;
};

/// Interior-point QP backend over the scenario tree (name "tree_ipm", the default).
/// Statuses: kOptimal (checked with MaxViolation), kInfeasible (the elastic optimum breaks
/// a bound by more than kQpFeasibilityTol), kIterationLimit, and kNumericalError should an
/// iterate ever turn non-finite. It converges when complementarity is met, the largest
/// bound-row residual is at most 1e-9 and the dual residual meets TreeIpmOptions's test; a
/// solution reports both residuals of its last iterate. Keeps its workspace between calls
/// (reallocating only when the tree grows); no warm start, so an answer never depends on
/// earlier calls.
class TreeIpmQpSolver final : public QpSolver {
 public:
  explicit TreeIpmQpSolver(const TreeIpmOptions& options = {});
  ~TreeIpmQpSolver() override;
  TreeIpmQpSolver(const TreeIpmQpSolver&) = delete;
  TreeIpmQpSolver& operator=(const TreeIpmQpSolver&) = delete;

  /// "tree_ipm".
  std::string name() const override { return "tree_ipm"; }

  /// The variant of the per-bound passes in use: "avx512f" or "baseline".
  std::string bound_passes() const;

  /// Solves the QP; throws std::invalid_argument (naming the field) on a malformed problem.
  QpSolution Solve(const MultiFutureQp& problem) override;

 private:
  struct Workspace;
  TreeIpmOptions options_;
  std::unique_ptr<Workspace> ws_;
};

}  // namespace ddp::planner
