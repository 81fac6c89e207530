#pragma once

/// @file
/// The multi-future speed QP of the paper (§IV-A): one ego trajectory shared ("locked")
/// over steps 0..d, then one branch per future up to step N. Each branch keeps its
/// future's corridor lb_i ≤ s ≤ ub_i; the trunk therefore keeps every future's.
///
/// Decision variables per branch i: s, v, a at steps 0..N and jerk j at steps 0..N−1, with
/// piecewise-constant-jerk dynamics from the fixed initial state (FORMATS.md §2):
///   s_{k+1} = s_k + v_k dt + a_k dt²/2 + j_k dt³/6
///   v_{k+1} = v_k + a_k dt + j_k dt²/2
///   a_{k+1} = a_k + j_k dt
/// Branch i's values at steps 0..d (and jerks 0..d−1) equal every other branch's.
/// Cost: Σ_i p_i [Σ_{k=1..N} w_v (v_k − v_ref)² + w_a a_k² + Σ_{k=0..N−1} w_j j_k² − w_s s_N],
/// i.e. ½xᵀWx + qᵀx over the tree with the trunk counted once (Σ p_i = 1).
/// Bounds at steps 1..N: lb_i[k] ≤ s_k ≤ ub_i[k], 0 ≤ v_k ≤ v_max, a_min ≤ a_k ≤ a_max;
/// j_min ≤ j_k ≤ j_max at steps 0..N−1. Infinite s bounds mean "no bound".

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "planner/core/limits.h"
#include "planner/core/trajectory.h"

namespace ddp::planner {

/// One branch's data: probability and corridor (vectors of N+1 values; entry 0 unused).
struct QpBranch {
  double probability = 1.0;
  Eigen::VectorXd lb;
  Eigen::VectorXd ub;
};

/// A complete multi-future QP instance. Invariants: steps ≥ 1, 0 ≤ decision_step ≤ steps,
/// branches non-empty, probabilities > 0 summing to 1, lb/ub of size steps+1.
struct MultiFutureQp {
  Horizon horizon;
  EgoState initial;
  Limits limits;
  Weights weights;
  int decision_step = 0;
  std::vector<QpBranch> branches;
};

enum class QpStatus {
  kOptimal,         ///< solved; every bound and the dynamics hold to tolerance
  kInfeasible,      ///< no trajectory satisfies the bounds
  kIterationLimit,  ///< the solver stopped before converging; the iterate is not a plan
  kNumericalError,  ///< the solver failed for numerical reasons
};

/// "optimal", "infeasible", "iteration_limit", "numerical_error".
const char* ToString(QpStatus status);

struct QpSolution {
  QpStatus status = QpStatus::kNumericalError;
  double cost = 0.0;                       ///< the cost above, when optimal
  std::vector<BranchTrajectory> branches;  ///< one per QpBranch, when optimal
  int iterations = 0;
  /// The backend's convergence measures at its last iterate, where it reports them (tree_ipm:
  /// the largest bound-row residual, and the reduced gradient relative to the largest
  /// multiplier, as TreeIpmOptions states its tests); 0 where it does not (ipopt).
  double primal_residual = 0.0;
  double dual_residual = 0.0;
};

}  // namespace ddp::planner
