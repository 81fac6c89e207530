#include "planner/tree_ipm_qp_solver.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "planner/qp_verify.h"

namespace ddp::planner {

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

/// One value per bound of a node: (s, v, a, jerk) × (lower, upper). Each bound is the
/// elastic row σ(Y − b) + e − w = 0 with slack w ≥ 0 (dual z) and elastic slack e ≥ 0
/// (dual f) that costs ρ·e, so stationarity in e reads ρ − z − f = 0.
using Side8 = Eigen::Array<double, 8, 1>;
/// s, v, a of a node and the jerk on the edge into it.
using Vec4 = Eigen::Vector4d;

Side8 Expand(const Vec4& y) {
  Side8 r;
  r << y(0), y(0), y(1), y(1), y(2), y(2), y(3), y(3);
  return r;
}

Vec4 Collapse(const Side8& x) { return Vec4(x(0) + x(1), x(2) + x(3), x(4) + x(5), x(6) + x(7)); }

/// x ↦ Ax, Aᵀx and the products with A for the triple integrator A = [1 h h²/2; 0 1 h;
/// 0 0 1], written out since A is unit upper triangular (about half of a dense product).
struct Integrator {
  double h = 0.0, h2 = 0.0;  // dt, dt²/2

  Eigen::Vector3d Mul(const Eigen::Vector3d& x) const {
    return Eigen::Vector3d(x(0) + h * x(1) + h2 * x(2), x(1) + h * x(2), x(2));
  }
  Eigen::Vector3d MulT(const Eigen::Vector3d& x) const {
    return Eigen::Vector3d(x(0), h * x(0) + x(1), h2 * x(0) + h * x(1) + x(2));
  }
  /// M·A for any M.
  Eigen::Matrix3d RightMul(const Eigen::Matrix3d& m) const {
    Eigen::Matrix3d r;
    r.col(0) = m.col(0);
    r.col(1) = h * m.col(0) + m.col(1);
    r.col(2) = h2 * m.col(0) + h * m.col(1) + m.col(2);
    return r;
  }
  /// AᵀPA.
  Eigen::Matrix3d Congruence(const Eigen::Matrix3d& p) const {
    const Eigen::Matrix3d q = RightMul(p);
    Eigen::Matrix3d r;
    r.row(0) = q.row(0);
    r.row(1) = h * q.row(0) + q.row(1);
    r.row(2) = h2 * q.row(0) + h * q.row(1) + q.row(2);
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

/// Everything about one tree node, kept together so that each sweep over the tree streams
/// one record per node.
struct Node {
  // problem
  int parent = -1;           // -1: the fixed initial state
  Vec4 cost_diag, cost_lin;  // diagonal Hessian and gradient at zero of the cost
  Side8 bound, mask, sign;   // mask 0 where there is no bound; sign = σ·mask
  // iterate and step
  Vec4 y, dy, ddy;  // ddy: a refinement of dy
  Side8 w, z, e, f, dw, dz, de, df;
  // per iteration
  Side8 inv_w, inv_z, inv_e, inv_f;
  Side8 cond;      // 1 / (e/f + w/z): curvature the eliminated bound adds to Y
  Side8 rc, rf;    // bound-row and elastic-stationarity residuals
  Side8 rhs;       // dz = cond·(rhs − σΔY) once w, e and f are eliminated
  Side8 cwz, cef;  // affine cross products for the corrector
  Vec4 grad;       // ∇cost − Σσz
  Vec4 hdiag;      // Newton Hessian diagonal: cost plus bounds
  Vec4 lin;        // Newton linear term
  // Riccati: the jerk law Δj = k + gain·Δx_parent, and the sums children leave here
  Eigen::Matrix3d schur_sum;  // Σ over children of their Schur complements
  Eigen::Vector3d p_sum, adj_sum;
  Eigen::Vector3d m_vec, gain;
  double s_inv = 0.0, k_ff = 0.0;
};

/// What a residual sweep measures at the current iterate.
struct Measures {
  double mu = 0.0;      // mean complementarity
  double primal = 0.0;  // largest bound-row or elastic residual
  double dual = 0.0;    // reduced gradient relative to scale
  double scale = 1.0;   // largest net multiplier, at least 1
};

/// What a step does: its largest −dx/x over slacks and duals (for the fraction to
/// boundary), and for the affine step c2 = Σ dw·dz + de·df, as its complementarity is
/// Σ(w+αdw)(z+αdz) + (e+αde)(f+αdf) = (1 − α)·Σ(wz + ef) + α²·c2.
struct StepSums {
  double ratio = 0.0;
  double c2 = 0.0;
};

}  // namespace

/// The tree and its sweeps, sized for the largest tree seen so far and reused.
struct TreeIpmQpSolver::Workspace {
  int m = -1, n = -1, d = -1;  // shape of the last setup; nodes = d + m(N − d)
  int count = 0;
  double dt = -1.0, rho = 0.0, active = 0.0;
  Eigen::Matrix3d a;  // x_{k+1} = a x_k + b j_k
  Integrator ai;      // the same a, structured
  Eigen::Vector3d b;
  std::vector<Node> nodes;

  // branch nodes are stored step-major, so a sweep interleaves the m independent chains
  int Index(int i, int k) const { return k <= d ? k - 1 : d + (k - d - 1) * m + i; }
  void SetShape(int branches, int steps, int decision, double step_dt);
  void Load(const MultiFutureQp& qp);
  void Initialize(const MultiFutureQp& qp);
  Measures ResidualsAndPredictor(double alpha);
  void Corrector(double alpha_aff, double target_mu);
  void FactorNode(Node& node);
  void SweepNode(Node& node, const Vec4& lin);
  void Forward();
  double ModelResidual();
  void Refine();
  StepSums Recover(bool corrector, double alpha_aff, double target_mu);
  void Simulate(const MultiFutureQp& qp, std::vector<BranchTrajectory>& out) const;
};

void TreeIpmQpSolver::Workspace::SetShape(int branches, int steps, int decision, double step_dt) {
  if (branches != m || steps != n || decision != d) {
    m = branches;
    n = steps;
    d = decision;
    count = d + m * (n - d);
    if (static_cast<int>(nodes.size()) < count) nodes.resize(count);
    for (int k = 1; k <= d; ++k) nodes[k - 1].parent = k - 2;
    for (int i = 0; i < m; ++i) {
      for (int k = d + 1; k <= n; ++k) {
        nodes[Index(i, k)].parent = k == d + 1 ? d - 1 : Index(i, k - 1);
      }
    }
  }
  if (step_dt != dt) {
    dt = step_dt;
    a << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
    ai.h = dt;
    ai.h2 = dt * dt / 2;
    b << dt * dt * dt / 6, dt * dt / 2, dt;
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
    node.cost_diag = Vec4(0.0, 2 * p * wt.w_v, 2 * p * wt.w_a, 2 * p * wt.w_j);
    node.cost_lin = Vec4(k == n ? -p * wt.w_s : 0.0, -2 * p * wt.w_v * wt.v_ref, 0.0, 0.0);
    const double bounds[8] = {lo, hi, 0.0, lim.v_max, lim.a_min, lim.a_max, lim.j_min, lim.j_max};
    for (int g = 0; g < 8; ++g) {
      const bool used = std::isfinite(bounds[g]);
      node.bound(g) = used ? bounds[g] : 0.0;
      node.mask(g) = used ? 1.0 : 0.0;
      node.sign(g) = used ? ((g & 1) ? -1.0 : 1.0) : 0.0;
    }
    active += node.mask.sum();
    node.schur_sum.setZero();
    node.p_sum.setZero();
    node.adj_sum.setZero();
  }
}

void TreeIpmQpSolver::Workspace::Initialize(const MultiFutureQp& qp) {
  // coast at zero jerk from the initial state; the elastic slacks make any point interior
  const Eigen::Vector3d x0(qp.initial.s, qp.initial.v, qp.initial.a);
  const double mu = kInitialMuPerPenalty * rho;
  for (int i = 0; i < count; ++i) {
    Node& node = nodes[i];
    const Eigen::Vector3d xp = node.parent < 0 ? x0 : nodes[node.parent].y.head<3>().eval();
    node.y << a * xp, 0.0;
    node.dy.setZero();
    const Side8 y8 = Expand(node.y);
    for (int g = 0; g < 8; ++g) {
      if (node.mask(g) == 0.0) {
        // unused: benign values that the mask keeps out of every sum and step
        node.w(g) = node.z(g) = node.e(g) = node.f(g) = 1.0;
        continue;
      }
      CentredSide(node.sign(g) * (y8(g) - node.bound(g)), mu, rho, node.w(g), node.z(g), node.e(g),
                  node.f(g));
    }
    node.dw.setZero();
    node.dz.setZero();
    node.de.setZero();
    node.df.setZero();
  }
}

// Riccati factorization of one node, children first: they have added their Schur
// complements to schur_sum. Adds this edge's Schur complement to the parent's.
void TreeIpmQpSolver::Workspace::FactorNode(Node& node) {
  Eigen::Matrix3d p = node.schur_sum;
  p.diagonal() += node.hdiag.head<3>();
  node.schur_sum.setZero();
  const double g = node.hdiag(3);
  if (p.diagonal().maxCoeff() <= kPlainRiccatiLimit) {
    // plain form: AᵀPA − MMᵀ/S loses only ε·|P| to cancellation, negligible while P is small
    const Eigen::Vector3d pb = p * b;
    node.s_inv = 1.0 / (g + b.dot(pb));
    node.m_vec = ai.MulT(pb);
    node.gain = -node.s_inv * node.m_vec;
    if (node.parent >= 0) {
      // gain = −M/S, so M·gainᵀ = −MMᵀ/S
      nodes[node.parent].schur_sum += ai.Congruence(p) + node.m_vec * node.gain.transpose();
    }
    return;
  }
  const Eigen::Matrix3d lt = SemidefiniteCholesky(p).transpose();
  // square-root form: with P = LLᵀ, Z = [√G 0; LᵀB LᵀA] has ZᵀZ = [S Mᵀ; M AᵀPA]; one
  // Householder reflection of Z's first column leaves W with WᵀW = AᵀPA − MMᵀ/S, so the
  // Schur complement is formed without cancelling huge barrier terms against each other
  const Eigen::Vector3d ltb = lt * b;
  const Eigen::Matrix3d lta = ai.RightMul(lt);
  const double s = g + ltb.squaredNorm();
  node.s_inv = 1.0 / s;
  node.m_vec.noalias() = lta.transpose() * ltb;
  node.gain = -node.s_inv * node.m_vec;
  if (node.parent < 0) return;
  // reflector v = [√G; LᵀB] + β e₁ with β = √S, so vᵀv = 2β(β + √G)
  const double beta = std::sqrt(s);
  const double tau = 1.0 / (beta * (std::sqrt(g) + beta));
  const Eigen::Matrix3d w = lta - (tau * ltb) * node.m_vec.transpose();
  nodes[node.parent].schur_sum.noalias() += w.transpose() * w;
}

// Backward Riccati sweep of one node for the Newton model ½ΔᵀHΔ + linᵀΔ: its feedforward
// jerk, and its share of the parent's cost-to-go gradient.
void TreeIpmQpSolver::Workspace::SweepNode(Node& node, const Vec4& lin) {
  const Eigen::Vector3d p = lin.head<3>() + node.p_sum;
  node.p_sum.setZero();
  node.k_ff = -(lin(3) + b.dot(p)) * node.s_inv;
  if (node.parent >= 0) nodes[node.parent].p_sum += ai.MulT(p) + node.m_vec * node.k_ff;
}

// Forward Riccati sweep: the step dy of every node from the fixed initial state.
void TreeIpmQpSolver::Workspace::Forward() {
  for (int i = 0; i < count; ++i) {
    Node& node = nodes[i];
    Eigen::Vector3d dxp = Eigen::Vector3d::Zero();
    if (node.parent >= 0) dxp = nodes[node.parent].dy.head<3>();
    const double du = node.k_ff + node.gain.dot(dxp);
    node.dy << ai.Mul(dxp) + b * du, du;
  }
}

// Sweep 1 (backward): takes the pending step alpha·d, measures residuals, the adjoint
// (reduced gradient), factors the Newton matrix and runs the predictor's backward sweep.
Measures TreeIpmQpSolver::Workspace::ResidualsAndPredictor(double alpha) {
  Measures out;
  double comp = 0.0, dual = 0.0;
  for (int i = count - 1; i >= 0; --i) {
    Node& node = nodes[i];
    if (alpha > 0.0) {
      node.y += alpha * node.dy;
      node.w += alpha * node.dw;
      node.z += alpha * node.dz;
      node.e += alpha * node.de;
      node.f += alpha * node.df;
    }
    const Side8 y8 = Expand(node.y);
    node.rc = node.sign * (y8 - node.bound) + node.mask * (node.e - node.w);
    node.rf = node.mask * (rho - node.z - node.f);
    const Vec4 net = Collapse(node.sign * node.z);
    node.grad = node.cost_diag.cwiseProduct(node.y) + node.cost_lin - net;
    comp += (node.mask * (node.w * node.z + node.e * node.f)).sum();
    out.primal = std::max({out.primal, node.rc.abs().maxCoeff(), node.rf.abs().maxCoeff() / rho});
    out.scale = std::max(out.scale, net.cwiseAbs().maxCoeff());
    // adjoint: the total derivative through the subtree, the dynamics eliminated
    const Eigen::Vector3d adj = node.grad.head<3>() + node.adj_sum;
    node.adj_sum.setZero();
    dual = std::max(dual, std::abs(node.grad(3) + b.dot(adj)));
    if (node.parent >= 0) nodes[node.parent].adj_sum += ai.MulT(adj);
    // Newton matrix: the bounds eliminated per scalar, then the Riccati factor
    // three divisions per bound instead of five: 1/w and 1/z from 1/(wz), 1/e and 1/f
    // from 1/(ef)
    const Side8 inv_wz = (node.w * node.z).inverse();
    const Side8 inv_ef = (node.e * node.f).inverse();
    node.inv_w = node.z * inv_wz;
    node.inv_z = node.w * inv_wz;
    node.inv_e = node.f * inv_ef;
    node.inv_f = node.e * inv_ef;
    // the eliminated pair (w, e) acts on Y like two springs in series
    node.cond = node.mask / (node.e * node.inv_f + node.w * node.inv_z);
    node.hdiag = node.cost_diag + Collapse(node.cond);
    FactorNode(node);
    // predictor (complementarity target 0): rhs = −rc + (ef + e·rf)/f − wz/z
    node.rhs = node.e * (1.0 + node.rf * node.inv_f) - node.w - node.rc;
    node.lin = node.grad - Collapse(node.sign * node.cond * node.rhs);
    SweepNode(node, node.lin);
  }
  out.mu = active > 0.0 ? comp / (2 * active) : 0.0;
  out.dual = dual / out.scale;
  return out;
}

// Sweep 3 (backward): the corrector's right-hand side (centring target_mu, the affine
// cross products scaled by the affine step) and its backward Riccati sweep.
void TreeIpmQpSolver::Workspace::Corrector(double alpha_aff, double target_mu) {
  for (int i = count - 1; i >= 0; --i) {
    Node& node = nodes[i];
    const Side8 rwz = node.w * node.z + alpha_aff * node.cwz - target_mu;
    const Side8 ref = node.e * node.f + alpha_aff * node.cef - target_mu;
    node.rhs = (ref + node.e * node.rf) * node.inv_f - rwz * node.inv_z - node.rc;
    node.lin = node.grad - Collapse(node.sign * node.cond * node.rhs);
    SweepNode(node, node.lin);
  }
}

// Reduced gradient (max norm) of the Newton model ½ΔᵀHΔ + linᵀΔ at the current step:
// zero in exact arithmetic.
double TreeIpmQpSolver::Workspace::ModelResidual() {
  double worst = 0.0;
  for (int i = count - 1; i >= 0; --i) {
    Node& node = nodes[i];
    const Vec4 g = node.hdiag.cwiseProduct(node.dy) + node.lin;
    const Eigen::Vector3d adj = g.head<3>() + node.adj_sum;
    node.adj_sum.setZero();
    worst = std::max(worst, std::abs(g(3) + b.dot(adj)));
    if (node.parent >= 0) nodes[node.parent].adj_sum += ai.MulT(adj);
  }
  return worst;
}

// One step of iterative refinement: solves the model again with its residual gradient as
// the linear term and adds the correction.
void TreeIpmQpSolver::Workspace::Refine() {
  for (int i = count - 1; i >= 0; --i) {
    Node& node = nodes[i];
    SweepNode(node, node.hdiag.cwiseProduct(node.dy) + node.lin);
  }
  for (int i = 0; i < count; ++i) {
    Node& node = nodes[i];
    Eigen::Vector3d dxp = Eigen::Vector3d::Zero();
    if (node.parent >= 0) dxp = nodes[node.parent].ddy.head<3>();
    const double du = node.k_ff + node.gain.dot(dxp);
    node.ddy << ai.Mul(dxp) + b * du, du;
  }
  for (int i = 0; i < count; ++i) nodes[i].dy += nodes[i].ddy;
}

// Recovers the eliminated bound variables from dy and measures the step: the largest
// ratio for the fraction to boundary and the complementarity polynomial. The predictor
// also keeps its cross products for the corrector.
StepSums TreeIpmQpSolver::Workspace::Recover(bool corrector, double alpha_aff, double target_mu) {
  StepSums out;
  for (int i = 0; i < count; ++i) {
    Node& node = nodes[i];
    const Side8 dy8 = Expand(node.dy);
    const Side8 rwz = corrector ? (node.w * node.z + alpha_aff * node.cwz - target_mu).eval()
                                : (node.w * node.z).eval();
    const Side8 ref = corrector ? (node.e * node.f + alpha_aff * node.cef - target_mu).eval()
                                : (node.e * node.f).eval();
    node.dz = node.cond * (node.rhs - node.sign * dy8);
    node.df = node.rf - node.dz;
    node.dw = -node.mask * (rwz + node.w * node.dz) * node.inv_z;
    node.de = -node.mask * (ref + node.e * node.df) * node.inv_f;
    out.ratio = std::max(out.ratio, ((-node.dw * node.inv_w).max(-node.dz * node.inv_z))
                                        .max((-node.de * node.inv_e).max(-node.df * node.inv_f))
                                        .maxCoeff());
    if (!corrector) {
      // the affine step solves z·dw + w·dz = −wz exactly, so only the α² term is needed
      node.cwz = node.dw * node.dz;
      node.cef = node.de * node.df;
      out.c2 += (node.cwz + node.cef).sum();
    }
  }
  return out;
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
      const double j = std::min(std::max(nodes[Index(i, k + 1)].y(3), lim.j_min), lim.j_max);
      br.j[k] = j;
      br.s[k + 1] = br.s[k] + br.v[k] * dt + br.a[k] * dt * dt / 2 + j * dt * dt * dt / 6;
      br.v[k + 1] = br.v[k] + br.a[k] * dt + j * dt * dt / 2;
      br.a[k + 1] = br.a[k] + j * dt;
    }
  }
}

TreeIpmQpSolver::TreeIpmQpSolver(const TreeIpmOptions& options)
    : options_(options), ws_(std::make_unique<Workspace>()) {}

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
    ws.Forward();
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
    ws.Forward();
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
