#include "planner/qp/tree_ipm/tree_ipm_qp_solver.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "planner/qp/qp_verify.h"
#include "planner/qp/tree_ipm/tree_ipm_bounds.h"

namespace ddp::planner {

using tree_ipm::BoundPasses;
using tree_ipm::BoundSums;
using tree_ipm::Lanes4;
using tree_ipm::Lanes8;
using tree_ipm::NodeBounds;
using tree_ipm::StepSums;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Starting complementarity per unit penalty: every bound starts centred with its duals
// near the middle of [0, ρ] and slacks of a few metres, so the large dual residual of a
// start that breaks bounds is balanced by an equally large μ.
constexpr double kInitialMuPerPenalty = 3.0;
// Smallest fraction-to-boundary factor of the step length.
constexpr double kMinStepFraction = 0.995;
// Complementarity floor per squared multiplier size: past a barrier curvature λ²/μ of
// about 1e20 even the square-root Riccati with refinement loses the Newton step. Only
// large multipliers reach it: an infeasible problem's (near ρ) or degenerate ones.
constexpr double kCurvatureFloor = 1e-20;
// A corrector step is refined once when its own model's reduced gradient exceeds this
// (times the multiplier scale): well below the dual tolerance, so it never limits it.
constexpr double kRefineTolerance = 1e-11;
// Refinement is considered only once μ (relative to the multipliers) is below this: before
// that the barrier curvature is moderate and the next iteration corrects any roundoff.
constexpr double kRefineBelowMu = 1e-6;
// Below this largest diagonal entry of P the Riccati step uses the plain (cheaper) form;
// above it the square-root form, which does not cancel huge barrier terms.
constexpr double kPlainRiccatiLimit = 1e8;
// The corrector never aims below this fraction of the stopping complementarity: a plunge
// far past it only buys barrier curvature that double precision cannot resolve.
constexpr double kTargetFloor = 0.1;
// Once complementarity and primal residuals are met, the dual residual gets this many
// iterations to reach its tolerance before kLooseDualFactor times it is accepted.
constexpr int kPolishIterations = 3;
constexpr double kLooseDualFactor = 1e3;
// Largest primal residual (bound rows) accepted at convergence.
constexpr double kPrimalTolerance = 1e-9;

/// x ↦ Ax, Aᵀx and the products with A for the triple integrator A = [1 h h²/2; 0 1 h;
/// 0 0 1], written out since A is unit upper triangular (about half of a dense product).
struct Integrator {
  double h = 0.0, h2 = 0.0;  // dt, dt²/2

  /// acc += Aᵀx.
  void AddMulT(const double* x, double* acc) const {
    acc[0] += x[0];
    acc[1] += h * x[0] + x[1];
    acc[2] += h2 * x[0] + h * x[1] + x[2];
  }

  /// M·A for any M.
  Eigen::Matrix3d RightMul(const Eigen::Matrix3d& m) const {
    Eigen::Matrix3d r;
    r.col(0) = m.col(0);
    r.col(1) = h * m.col(0) + m.col(1);
    r.col(2) = h2 * m.col(0) + h * m.col(1) + m.col(2);
    return r;
  }
};

/// Lower-triangular L with LLᵀ = P for a symmetric positive semidefinite 3×3 P; a pivot that
/// roundoff drives to zero or below gives a zero column (its true column is zero too).
Eigen::Matrix3d SemidefiniteCholesky(const Eigen::Matrix3d& p) {
  Eigen::Matrix3d l = Eigen::Matrix3d::Zero();
  const double d0 = p(0, 0);
  if (d0 > 0.0) {
    const double r = std::sqrt(d0);
    l(0, 0) = r;
    l(1, 0) = p(1, 0) / r;
    l(2, 0) = p(2, 0) / r;
  }
  const double d1 = p(1, 1) - l(1, 0) * l(1, 0);
  if (d1 > 0.0) {
    const double r = std::sqrt(d1);
    l(1, 1) = r;
    l(2, 1) = (p(2, 1) - l(2, 0) * l(1, 0)) / r;
  }
  const double d2 = p(2, 2) - l(2, 0) * l(2, 0) - l(2, 1) * l(2, 1);
  if (d2 > 0.0) l(2, 2) = std::sqrt(d2);
  return l;
}

/// Starting values of one bound with c0 = σ(Y − b): w − e = c0, w·z = e·f = μ and
/// z + f = ρ (centred, every residual zero), in closed form without cancellation.
void CentredSide(double c0, double mu, double rho, double& w, double& z, double& e, double& f) {
  const double root = std::sqrt(c0 * c0 * rho * rho + 4 * mu * mu);
  z = 2 * mu * rho / (c0 * rho + 2 * mu + root);
  f = 2 * mu * rho / (-c0 * rho + 2 * mu + root);
  w = mu / z;
  e = mu / f;
}

/// The Riccati record of one tree node: the jerk law Δj = k_ff + gain·Δx_parent, and the
/// sums its children leave here. Plain scalars: the recursion is sequential along each
/// chain, so the latency of a step is what counts, and small Eigen objects assembled from
/// vector lanes go through the stack (a store-forwarding stall per node).
struct Node {
  int parent = -1;      // -1: the fixed initial state
  double schur_sum[6];  // Σ over children of their Schur complements: 00 01 02 11 12 22
  double p_sum[3], adj_sum[3];
  double m_vec[3], gain[3];
  double s_inv = 0.0, k_ff = 0.0;
};

/// What a residual sweep measures at the current iterate.
struct Measures {
  double mu = 0.0;      // mean complementarity
  double primal = 0.0;  // largest bound-row or elastic residual
  double dual = 0.0;    // reduced gradient relative to scale
  double scale = 1.0;   // largest net multiplier, at least 1
};

Eigen::Vector3d Head3(const Lanes4& x) { return Eigen::Vector3d(x[0], x[1], x[2]); }

}  // namespace

/// The tree and its sweeps, sized for the largest tree seen so far and reused.
struct TreeIpmQpSolver::Workspace {
  int m = -1, n = -1, d = -1;  // shape of the last setup; nodes = d + m(N − d)
  int count = 0;
  double dt = -1.0, rho = 0.0, active = 0.0;
  Eigen::Matrix3d a;  // x_{k+1} = a x_k + b j_k
  Integrator ai;      // the same a, structured
  Eigen::Vector3d b;
  std::vector<Node> nodes;         // Riccati records
  std::vector<NodeBounds> bounds;  // the same nodes' bounds, iterate and Newton terms
  BoundPasses passes;

  // branch nodes are stored step-major, so a sweep interleaves the m independent chains
  int Index(int i, int k) const { return k <= d ? k - 1 : d + (k - d - 1) * m + i; }
  void SetShape(int branches, int steps, int decision, double step_dt);
  void Load(const MultiFutureQp& qp);
  void Initialize(const MultiFutureQp& qp);
  Measures ResidualsAndPredictor(double alpha);
  void Corrector(double alpha_aff, double target_mu);
  void FactorNode(Node& node, const Lanes4& hdiag);
  void FactorNodeSquareRoot(Node& node, double p00, double p01, double p02, double p11, double p12,
                            double p22, double g);
  void SweepNode(Node& node, const Lanes4& lin);
  void Forward(Lanes4 NodeBounds::*out);
  double ModelResidual();
  void Refine();
  StepSums Recover(bool corrector, double alpha_aff, double target_mu) {
    return passes.recover(bounds.data(), count, corrector, alpha_aff, target_mu);
  }
  void Simulate(const MultiFutureQp& qp, std::vector<BranchTrajectory>& out) const;
};

void TreeIpmQpSolver::Workspace::SetShape(int branches, int steps, int decision, double step_dt) {
  if (branches != m || steps != n || decision != d) {
    m = branches;
    n = steps;
    d = decision;
    count = d + m * (n - d);
    if (static_cast<int>(nodes.size()) < count) {
      nodes.resize(count);
      bounds.resize(count);
    }
    for (int k = 1; k <= d; ++k) nodes[k - 1].parent = k - 2;
    for (int i = 0; i < m; ++i) {
      for (int k = d + 1; k <= n; ++k) {
        nodes[Index(i, k)].parent = k == d + 1 ? d - 1 : Index(i, k - 1);
      }
    }
  }
  if (step_dt != dt) {
    dt = step_dt;
    const JerkStepCoefficients c = JerkStepCoefficients::For(dt);
    a << 1, c.dt, c.dt2, 0, 1, c.dt, 0, 0, 1;
    ai.h = c.dt;
    ai.h2 = c.dt2;
    b << c.dt3, c.dt2, c.dt;
  }
}

void TreeIpmQpSolver::Workspace::Load(const MultiFutureQp& qp) {
  const Weights& wt = qp.weights;
  const Limits& lim = qp.limits;
  double total = 0.0;
  for (const QpBranch& br : qp.branches) total += br.probability;
  active = 0.0;
  for (int i = 0; i < count; ++i) {
    Node& node = nodes[i];
    NodeBounds& nb = bounds[i];
    // the trunk carries every branch: weight Σp and the intersection of the corridors
    const bool trunk = i < d;
    const int k = trunk ? i + 1 : d + 1 + (i - d) / m;
    const int branch = trunk ? -1 : (i - d) % m;
    const double p = trunk ? total : qp.branches[branch].probability;
    double lo = -kInf, hi = kInf;
    if (trunk) {
      for (const QpBranch& br : qp.branches) {
        lo = std::max(lo, br.lb[k]);
        hi = std::min(hi, br.ub[k]);
      }
    } else {
      lo = qp.branches[branch].lb[k];
      hi = qp.branches[branch].ub[k];
    }
    nb.cost_diag = Lanes4{0.0, 2 * p * wt.w_v, 2 * p * wt.w_a, 2 * p * wt.w_j};
    nb.cost_lin = Lanes4{k == n ? -p * wt.w_s : 0.0, -2 * p * wt.w_v * wt.v_ref, 0.0, 0.0};
    // lanes 0–3 lower bounds of s, v, a, jerk; 4–7 their upper bounds
    const double limit[8] = {lo, 0.0, lim.a_min, lim.j_min, hi, lim.v_max, lim.a_max, lim.j_max};
    for (int g = 0; g < 8; ++g) {
      const bool used = std::isfinite(limit[g]);
      nb.bound[g] = used ? limit[g] : 0.0;
      nb.mask[g] = used ? 1.0 : 0.0;
      nb.sign[g] = used ? (g < 4 ? 1.0 : -1.0) : 0.0;
      active += nb.mask[g];
    }
    std::fill_n(node.schur_sum, 6, 0.0);
    std::fill_n(node.p_sum, 3, 0.0);
    std::fill_n(node.adj_sum, 3, 0.0);
  }
}

void TreeIpmQpSolver::Workspace::Initialize(const MultiFutureQp& qp) {
  // coast at zero jerk from the initial state; the elastic slacks make any point interior
  const Eigen::Vector3d x0(qp.initial.s, qp.initial.v, qp.initial.a);
  const double mu = kInitialMuPerPenalty * rho;
  for (int i = 0; i < count; ++i) {
    const int parent = nodes[i].parent;
    NodeBounds& nb = bounds[i];
    const Eigen::Vector3d xp = parent < 0 ? x0 : Head3(bounds[parent].y);
    const Eigen::Vector3d x = a * xp;
    nb.y = Lanes4{x(0), x(1), x(2), 0.0};
    nb.dy = Lanes4{};
    for (int g = 0; g < 8; ++g) {
      if (nb.mask[g] == 0.0) {
        // unused: benign values that the mask keeps out of every sum and step
        nb.w[g] = nb.z[g] = nb.e[g] = nb.f[g] = 1.0;
        continue;
      }
      double w, z, e, f;
      CentredSide(nb.sign[g] * (nb.y[g % 4] - nb.bound[g]), mu, rho, w, z, e, f);
      nb.w[g] = w;
      nb.z[g] = z;
      nb.e[g] = e;
      nb.f[g] = f;
    }
    nb.dw = nb.dz = nb.de = nb.df = Lanes8{};
  }
}

// Riccati factorization of one node, children first: they have added their Schur
// complements to schur_sum. Adds this edge's Schur complement to the parent's.
void TreeIpmQpSolver::Workspace::FactorNode(Node& node, const Lanes4& hdiag) {
  const double* sc = node.schur_sum;
  // P = Σ children + this node's Hessian, symmetric: p00 p01 p02 p11 p12 p22
  const double p00 = sc[0] + hdiag[0], p01 = sc[1], p02 = sc[2];
  const double p11 = sc[3] + hdiag[1], p12 = sc[4], p22 = sc[5] + hdiag[2];
  const double g = hdiag[3];
  std::fill_n(node.schur_sum, 6, 0.0);
  if (std::max({p00, p11, p22}) > kPlainRiccatiLimit) {
    FactorNodeSquareRoot(node, p00, p01, p02, p11, p12, p22, g);
    return;
  }
  // plain form: AᵀPA − MMᵀ/S loses only ε·|P| to cancellation, negligible while P is small
  const double h = ai.h, h2 = ai.h2;
  const double pb0 = p00 * b(0) + p01 * b(1) + p02 * b(2);
  const double pb1 = p01 * b(0) + p11 * b(1) + p12 * b(2);
  const double pb2 = p02 * b(0) + p12 * b(1) + p22 * b(2);
  const double s_inv = 1.0 / (g + (b(0) * pb0 + b(1) * pb1 + b(2) * pb2));
  // M = AᵀPB
  const double m0 = pb0, m1 = h * pb0 + pb1, m2 = h2 * pb0 + h * pb1 + pb2;
  node.s_inv = s_inv;
  node.m_vec[0] = m0;
  node.m_vec[1] = m1;
  node.m_vec[2] = m2;
  node.gain[0] = -s_inv * m0;
  node.gain[1] = -s_inv * m1;
  node.gain[2] = -s_inv * m2;
  if (node.parent < 0) return;
  // Q = PA (rows of the symmetric P), then AᵀQ, upper triangle only
  const double q01 = h * p00 + p01, q02 = h2 * p00 + h * p01 + p02;
  const double q11 = h * p01 + p11, q12 = h2 * p01 + h * p11 + p12;
  const double q22 = h2 * p02 + h * p12 + p22;
  double* out = nodes[node.parent].schur_sum;
  out[0] += p00 - m0 * m0 * s_inv;
  out[1] += q01 - m0 * m1 * s_inv;
  out[2] += q02 - m0 * m2 * s_inv;
  out[3] += h * q01 + q11 - m1 * m1 * s_inv;
  out[4] += h * q02 + q12 - m1 * m2 * s_inv;
  out[5] += h2 * q02 + h * q12 + q22 - m2 * m2 * s_inv;
}

// The square-root form of FactorNode, for a P whose huge barrier terms the plain form
// would cancel against each other (rare: a few nodes per solve, late).
void TreeIpmQpSolver::Workspace::FactorNodeSquareRoot(Node& node, double p00, double p01,
                                                      double p02, double p11, double p12,
                                                      double p22, double g) {
  Eigen::Matrix3d p;
  p << p00, p01, p02, p01, p11, p12, p02, p12, p22;
  const Eigen::Matrix3d lt = SemidefiniteCholesky(p).transpose();
  // with P = LLᵀ, Z = [√G 0; LᵀB LᵀA] has ZᵀZ = [S Mᵀ; M AᵀPA]; one Householder
  // reflection of Z's first column leaves W with WᵀW = AᵀPA − MMᵀ/S, so the Schur
  // complement is formed without cancelling huge barrier terms against each other
  const Eigen::Vector3d ltb = lt * b;
  const Eigen::Matrix3d lta = ai.RightMul(lt);
  const double s = g + ltb.squaredNorm();
  const Eigen::Vector3d m_vec = lta.transpose() * ltb;
  node.s_inv = 1.0 / s;
  for (int c = 0; c < 3; ++c) {
    node.m_vec[c] = m_vec(c);
    node.gain[c] = -node.s_inv * m_vec(c);
  }
  if (node.parent < 0) return;
  // reflector v = [√G; LᵀB] + β e₁ with β = √S, so vᵀv = 2β(β + √G)
  const double beta = std::sqrt(s);
  const double tau = 1.0 / (beta * (std::sqrt(g) + beta));
  const Eigen::Matrix3d w = lta - (tau * ltb) * m_vec.transpose();
  const Eigen::Matrix3d wtw = w.transpose() * w;
  double* out = nodes[node.parent].schur_sum;
  out[0] += wtw(0, 0);
  out[1] += wtw(0, 1);
  out[2] += wtw(0, 2);
  out[3] += wtw(1, 1);
  out[4] += wtw(1, 2);
  out[5] += wtw(2, 2);
}

// Backward Riccati sweep of one node for the Newton model ½ΔᵀHΔ + linᵀΔ: its feedforward
// jerk, and its share of the parent's cost-to-go gradient.
void TreeIpmQpSolver::Workspace::SweepNode(Node& node, const Lanes4& lin) {
  const double p[3] = {lin[0] + node.p_sum[0], lin[1] + node.p_sum[1], lin[2] + node.p_sum[2]};
  std::fill_n(node.p_sum, 3, 0.0);
  const double k = -(lin[3] + (b(0) * p[0] + b(1) * p[1] + b(2) * p[2])) * node.s_inv;
  node.k_ff = k;
  if (node.parent < 0) return;
  double* out = nodes[node.parent].p_sum;
  ai.AddMulT(p, out);
  out[0] += node.m_vec[0] * k;
  out[1] += node.m_vec[1] * k;
  out[2] += node.m_vec[2] * k;
}

// Forward Riccati sweep: the step (dy, or ddy for a refinement) of every node from the
// fixed initial state.
void TreeIpmQpSolver::Workspace::Forward(Lanes4 NodeBounds::*out) {
  const double h = ai.h, h2 = ai.h2;
  for (int i = 0; i < count; ++i) {
    const Node& node = nodes[i];
    double x0 = 0.0, x1 = 0.0, x2 = 0.0;
    if (node.parent >= 0) {
      const Lanes4& q = bounds[node.parent].*out;
      x0 = q[0];
      x1 = q[1];
      x2 = q[2];
    }
    const double du = node.k_ff + (node.gain[0] * x0 + node.gain[1] * x1 + node.gain[2] * x2);
    bounds[i].*out =
        Lanes4{x0 + h * x1 + h2 * x2 + b(0) * du, x1 + h * x2 + b(1) * du, x2 + b(2) * du, du};
  }
}

// Sweep 1: takes the pending step alpha·d and measures residuals (the pass over the
// bounds), then, backward over the tree, the adjoint (reduced gradient), the Riccati
// factorization of the Newton matrix and the predictor's backward sweep.
Measures TreeIpmQpSolver::Workspace::ResidualsAndPredictor(double alpha) {
  const BoundSums sums = passes.residual(bounds.data(), count, alpha, rho);
  Measures out;
  out.primal = sums.primal;
  out.scale = std::max(1.0, sums.scale);
  double dual = 0.0;
  for (int i = count - 1; i >= 0; --i) {
    Node& node = nodes[i];
    const NodeBounds& nb = bounds[i];
    // adjoint: the total derivative through the subtree, the dynamics eliminated
    const double adj[3] = {nb.grad[0] + node.adj_sum[0], nb.grad[1] + node.adj_sum[1],
                           nb.grad[2] + node.adj_sum[2]};
    std::fill_n(node.adj_sum, 3, 0.0);
    dual = std::max(dual, std::abs(nb.grad[3] + (b(0) * adj[0] + b(1) * adj[1] + b(2) * adj[2])));
    if (node.parent >= 0) ai.AddMulT(adj, nodes[node.parent].adj_sum);
    FactorNode(node, nb.hdiag);
    SweepNode(node, nb.lin);
  }
  out.mu = active > 0.0 ? sums.comp / (2 * active) : 0.0;
  out.dual = dual / out.scale;
  return out;
}

// Sweep 3 (backward): the corrector's right-hand side and its backward Riccati sweep.
void TreeIpmQpSolver::Workspace::Corrector(double alpha_aff, double target_mu) {
  passes.corrector(bounds.data(), count, alpha_aff, target_mu);
  for (int i = count - 1; i >= 0; --i) SweepNode(nodes[i], bounds[i].lin);
}

// Reduced gradient (max norm) of the Newton model ½ΔᵀHΔ + linᵀΔ at the current step:
// zero in exact arithmetic.
double TreeIpmQpSolver::Workspace::ModelResidual() {
  double worst = 0.0;
  for (int i = count - 1; i >= 0; --i) {
    Node& node = nodes[i];
    const NodeBounds& nb = bounds[i];
    const Lanes4 g = nb.hdiag * nb.dy + nb.lin;
    const double adj[3] = {g[0] + node.adj_sum[0], g[1] + node.adj_sum[1], g[2] + node.adj_sum[2]};
    std::fill_n(node.adj_sum, 3, 0.0);
    worst = std::max(worst, std::abs(g[3] + (b(0) * adj[0] + b(1) * adj[1] + b(2) * adj[2])));
    if (node.parent >= 0) ai.AddMulT(adj, nodes[node.parent].adj_sum);
  }
  return worst;
}

// One step of iterative refinement: solves the model again with its residual gradient as
// the linear term and adds the correction.
void TreeIpmQpSolver::Workspace::Refine() {
  for (int i = count - 1; i >= 0; --i) {
    const NodeBounds& nb = bounds[i];
    SweepNode(nodes[i], nb.hdiag * nb.dy + nb.lin);
  }
  Forward(&NodeBounds::ddy);
  for (int i = 0; i < count; ++i) bounds[i].dy += bounds[i].ddy;
}

void TreeIpmQpSolver::Workspace::Simulate(const MultiFutureQp& qp,
                                          std::vector<BranchTrajectory>& out) const {
  const Limits& lim = qp.limits;
  out.resize(qp.branches.size());
  for (int i = 0; i < m; ++i) {
    BranchTrajectory& br = out[i];
    br = BranchTrajectory::Starting(qp.initial, n);
    // exact dynamics from the jerks (clipped to their limits), so only bounds can be off
    for (int k = 0; k < n; ++k) {
      const double j = std::min(std::max(bounds[Index(i, k + 1)].y[3], lim.j_min), lim.j_max);
      br.StepFrom(k, j, dt);
    }
  }
}

TreeIpmQpSolver::TreeIpmQpSolver(const TreeIpmOptions& options)
    : options_(options), ws_(std::make_unique<Workspace>()) {
  ws_->passes = tree_ipm::SelectBoundPasses(options_.max_vector_lanes);
}

std::string TreeIpmQpSolver::bound_passes() const { return ws_->passes.name; }

TreeIpmQpSolver::~TreeIpmQpSolver() = default;

QpSolution TreeIpmQpSolver::Solve(const MultiFutureQp& problem) {
  ValidateQp(problem);
  Workspace& ws = *ws_;
  ws.rho = options_.penalty;
  ws.SetShape(static_cast<int>(problem.branches.size()), problem.horizon.steps,
              problem.decision_step, problem.horizon.dt);
  ws.Load(problem);
  ws.Initialize(problem);

  QpSolution solution;
  bool converged = false, broken = false;
  int iter = 0;
  double alpha = 0.0;  // the step taken last, applied by the next sweep
  int polish = 0;      // iterations that met every test but the dual residual
  for (;; ++iter) {
    const Measures at = ws.ResidualsAndPredictor(alpha);
    solution.primal_residual = at.primal;
    solution.dual_residual = at.dual;
    if (!std::isfinite(at.mu) || !std::isfinite(at.primal) || !std::isfinite(at.dual)) {
      broken = true;  // never seen on any test problem; a guard, not a path
      break;
    }
    // with multipliers of size λ the barrier curvature λ²/μ must stay far from 1/ε, so
    // large multipliers (an infeasible problem's are near ρ) end the descent earlier
    const double mu_target = std::max(options_.mu_tolerance, kCurvatureFloor * at.scale * at.scale);
    if (at.mu <= mu_target && at.primal <= kPrimalTolerance) {
      // complementarity is done; the dual residual may still need a step or two, but
      // where roundoff in the dual steps of active bounds keeps it above tolerance, a few
      // tries suffice to accept it at a looser level
      ++polish;
      if (at.dual <= options_.dual_tolerance ||
          (polish > kPolishIterations && at.dual <= kLooseDualFactor * options_.dual_tolerance)) {
        converged = true;
        break;
      }
    }
    if (iter >= options_.max_iterations) break;
    // Mehrotra predictor: the affine-scaling step and the complementarity it would reach
    ws.Forward(&NodeBounds::dy);
    const StepSums aff = ws.Recover(false, 0.0, 0.0);
    // fraction to boundary, nearer 1 as μ falls (relative to the multipliers) for a fast
    // endgame
    const double tau = std::max(kMinStepFraction, 1.0 - at.mu / at.scale);
    const double alpha_aff = aff.ratio > tau ? tau / aff.ratio : 1.0;
    const double mu_aff =
        (1.0 - alpha_aff) * at.mu + alpha_aff * alpha_aff * aff.c2 / (2 * std::max(ws.active, 1.0));
    const double ratio = std::clamp(mu_aff / at.mu, 0.0, 1.0);
    // corrector: centring σμ with σ = (μ_aff/μ)³ plus the second-order term, scaled by the
    // affine step (at full size it overshoots, and can cycle, when that step is short)
    const double target_mu = std::max(ratio * ratio * ratio * at.mu, kTargetFloor * mu_target);
    ws.Corrector(alpha_aff, target_mu);
    ws.Forward(&NodeBounds::dy);
    // one step of iterative refinement where roundoff (barrier terms far beyond the
    // cost's scale) left the step short of solving its own model
    if (at.mu < kRefineBelowMu * at.scale && ws.ModelResidual() > kRefineTolerance * at.scale) {
      ws.Refine();
    }
    const StepSums step = ws.Recover(true, alpha_aff, target_mu);
    alpha = step.ratio > tau ? tau / step.ratio : 1.0;
  }
  solution.iterations = iter;
  if (!converged) {
    solution.status = broken ? QpStatus::kNumericalError : QpStatus::kIterationLimit;
    return solution;
  }
  ws.Simulate(problem, solution.branches);
  // the elastic optimum breaks a bound only when no trajectory meets them all
  FinishVerified(problem, QpStatus::kInfeasible, &solution);
  return solution;
}

}  // namespace ddp::planner
