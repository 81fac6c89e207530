#pragma once

/// @file
/// Evaluates a candidate solution against its MultiFutureQp: the objective (FORMATS.md
/// §2) and the largest violation of dynamics, bounds and the shared trunk. Backends call
/// this before they report kOptimal, so a wrong answer is never passed as optimal.

#include "planner/qp/multi_future_qp.h"

namespace ddp::planner {

/// Full cost of one branch: Σ_{k=1..N}[w_v (v_k − v_ref)² + w_a a_k²] + Σ_{k<N} w_j j_k² − w_s s_N.
double BranchCost(const BranchTrajectory& b, const Weights& w);

/// Probability-weighted sum of branch costs (the trunk is inside every branch, Σp = 1).
double TreeCost(const MultiFutureQp& problem, const std::vector<BranchTrajectory>& branches);

/// Largest violation (m, m/s, m/s² or m/s³) of the dynamics, the initial state, the bounds
/// at steps 1..N and the trunk identity over steps 0..d. Infinity on a shape mismatch or a
/// non-finite entry.
double MaxViolation(const MultiFutureQp& problem, const std::vector<BranchTrajectory>& branches);

/// Tolerance under which MaxViolation counts as satisfied.
inline constexpr double kQpFeasibilityTol = 1e-6;

/// The last step of every backend: a solution whose branches hold to kQpFeasibilityTol
/// becomes kOptimal with its TreeCost; otherwise its branches are dropped and it gets
/// `otherwise` (what a violation means depends on the backend).
void FinishVerified(const MultiFutureQp& problem, QpStatus otherwise, QpSolution* solution);

}  // namespace ddp::planner
