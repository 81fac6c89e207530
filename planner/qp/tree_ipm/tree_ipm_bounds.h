#pragma once

/// @file
/// The per-bound half of the tree IPM (tree_ipm_qp_solver.cc): every node's eight bounds —
/// s, v, a and the jerk into the node, each lower and upper — in the exact l1 elastic form,
/// and the three passes over them that need no tree structure. They are about three
/// quarters of the arithmetic of an iteration, independent per node, so they are compiled
/// twice — for AVX-512F and for the 2-lane baseline — and the CPU's best is picked once.
///
/// Each bound is the elastic row σ(Y − b) + e − w = 0 (σ = +1 lower, −1 upper) with slack
/// w ≥ 0 (dual z) and elastic slack e ≥ 0 (dual f) that costs ρ·e, so stationarity in e
/// reads ρ − z − f = 0. Newton's step eliminates w, e and f per bound, leaving
/// dz = cond·(rhs − σΔY) with cond = 1/(e/f + w/z) (see ResidualPass).

#include <string>

namespace ddp::planner::tree_ipm {

/// One value per bound of a node: lanes 0–3 are the lower bounds of s, v, a and the jerk,
/// lanes 4–7 their upper bounds. The compiler's vector type (not Eigen), so the passes can
/// be compiled for several instruction sets in one binary.
typedef double Lanes8 __attribute__((vector_size(64), aligned(64)));
/// s, v, a of a node and the jerk on the edge into it.
typedef double Lanes4 __attribute__((vector_size(32), aligned(32)));

/// The bound state of one tree node.
struct NodeBounds {
  // problem
  Lanes8 bound, mask, sign;    // mask 0 where there is no bound; sign = σ·mask
  Lanes4 cost_diag, cost_lin;  // diagonal Hessian and gradient at zero of the cost
  // iterate and step (dy is written by the tree recursion; ddy refines it)
  Lanes4 y, dy, ddy;
  Lanes8 w, z, e, f, dw, dz, de, df;
  // per iteration
  Lanes8 inv_w, inv_z, inv_e, inv_f;
  Lanes8 cond;      // 1 / (e/f + w/z): curvature the eliminated bound adds to Y
  Lanes8 rc, rf;    // bound-row and elastic-stationarity residuals
  Lanes8 rhs;       // dz = cond·(rhs − σΔY) once w, e and f are eliminated
  Lanes8 cwz, cef;  // affine cross products for the corrector
  Lanes4 grad;      // ∇cost − Σσz
  Lanes4 hdiag;     // Newton Hessian diagonal: cost plus the eliminated bounds
  Lanes4 lin;       // Newton linear term
};

/// What ResidualPass measures at the current iterate.
struct BoundSums {
  double comp = 0.0;    // Σ complementarity w·z + e·f over used bounds
  double primal = 0.0;  // largest bound-row or elastic residual (the latter over ρ)
  double scale = 0.0;   // largest net multiplier |Σσz| of a coordinate
};

/// What a step does: its largest −dx/x over slacks and duals (for the fraction to
/// boundary), and for the affine step c2 = Σ dw·dz + de·df, as its complementarity is
/// Σ(w+αdw)(z+αdz) + (e+αde)(f+αdf) = (1 − α)·Σ(wz + ef) + α²·c2.
struct StepSums {
  double ratio = 0.0;
  double c2 = 0.0;
};

/// The three passes compiled for one instruction set. Every variant performs the same
/// IEEE operations in the same order (no FMA contraction, sums in a fixed lane order), so
/// all give bit-identical results: the CPU never changes a plan.
struct BoundPasses {
  std::string name;  // "avx512f" or "baseline" (2 lanes: SSE2 or NEON)
  int lanes = 2;     // doubles per vector register the variant uses

  /// Backward over the nodes: takes the pending step alpha·d, measures the residuals,
  /// eliminates each bound into hdiag and forms the predictor's linear term lin.
  BoundSums (*residual)(NodeBounds* nodes, int count, double alpha, double rho) = nullptr;
  /// The corrector's linear term: centring target_mu, the affine cross products scaled
  /// by the affine step.
  void (*corrector)(NodeBounds* nodes, int count, double alpha_aff, double target_mu) = nullptr;
  /// The eliminated variables from dy and the step's sums; the predictor (corrector false)
  /// also keeps its cross products.
  StepSums (*recover)(NodeBounds* nodes, int count, bool corrector, double alpha_aff,
                      double target_mu) = nullptr;
};

/// The AVX-512F variant where the CPU has it and max_lanes ≥ 8, otherwise the 2-lane
/// baseline (x86-64's SSE2, aarch64's NEON).
BoundPasses SelectBoundPasses(int max_lanes = 8);

}  // namespace ddp::planner::tree_ipm
