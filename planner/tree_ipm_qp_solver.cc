#include "planner/tree_ipm_qp_solver.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Dense>

#include "planner/qp_verify.h"

namespace ddp::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kComponents = 4;  // s, v, a of a node and the jerk on the edge into it
constexpr int kGroups = 8;      // component × {lower, upper} bound
// Starting complementarity per unit penalty: every bound starts centred with its duals
// near the middle of [0, ρ] and slacks of a few metres, so the large dual residual of a
// start that breaks bounds is balanced by an equally large μ.
constexpr double kInitialMuPerPenalty = 3.0;
// Fraction-to-boundary factor of the step length.
constexpr double kStepFraction = 0.995;
// Corridors narrower than this are an equality s = (lb + ub)/2: two opposite bounds that
// are both active have degenerate duals, which an interior method cannot centre.
constexpr double kPinWidth = 1e-7;
// Complementarity floor per squared multiplier size: the barrier curvature λ²/μ must stay
// well below 1/ε for the Newton steps to keep their accuracy.
constexpr double kCurvatureFloor = 1e-16;
// A Newton step is refined once when its own model's reduced gradient exceeds this (times
// the multiplier scale): well below the dual tolerance, so refinement never limits it.
constexpr double kRefineTolerance = 1e-11;
// Largest primal residual (bound rows, pins) accepted at convergence.
constexpr double kPrimalTolerance = 1e-9;

/// +1 for a lower bound (Y − b ≥ 0), −1 for an upper one (b − Y ≥ 0).
constexpr double Sign(int group) { return (group & 1) ? -1.0 : 1.0; }
constexpr int ComponentOf(int group) { return group >> 1; }

/// One kind of bound (say "v ≤ v_max") at every node. Per node the elastic row
/// σ(Y − b) + e − w = 0 with slack w ≥ 0 (dual z) and elastic slack e ≥ 0 (dual f) costs
/// ρ·e, so stationarity in e reads ρ − z − f = 0.
struct SideGroup {
  std::vector<double> bound, mask;     // mask 0: no bound at that node
  std::vector<double> w, z, e, f;      // iterate
  std::vector<double> inv_w, inv_z, inv_e, inv_f;
  std::vector<double> cond;            // 1 / (e/f + w/z): curvature the bound adds to Y
  std::vector<double> rc, rf;          // bound-row and elastic-stationarity residuals
  std::vector<double> rhs;             // dz = cond·(rhs − σΔY) once w, e, f are eliminated
  std::vector<double> rwz, ref;        // complementarity right-hand sides
  std::vector<double> dw, dz, de, df;  // step
  std::vector<double> cwz, cef;        // affine cross products for the corrector

  void Reserve(int count) {
    for (std::vector<double>* v : {&bound, &mask, &w, &z, &e, &f, &inv_w, &inv_z, &inv_e, &inv_f,
                                   &cond, &rc, &rf, &rhs, &rwz, &ref, &dw, &dz, &de, &df, &cwz,
                                   &cef}) {
      v->resize(count);
    }
  }
};

/// Lower-triangular L with LLᵀ = P for a symmetric positive semidefinite 3×3 P; a pivot that
/// roundoff drives to zero or below gives a zero column (its true column is zero too).
Eigen::Matrix3d SemidefiniteCholesky(const Eigen::Matrix3d& p) {
  Eigen::Matrix3d l = Eigen::Matrix3d::Zero();
  for (int j = 0; j < 3; ++j) {
    double pivot = p(j, j);
    for (int k = 0; k < j; ++k) pivot -= l(j, k) * l(j, k);
    if (pivot <= 0.0) continue;
    const double root = std::sqrt(pivot);
    l(j, j) = root;
    for (int i = j + 1; i < 3; ++i) {
      double x = p(i, j);
      for (int k = 0; k < j; ++k) x -= l(i, k) * l(j, k);
      l(i, j) = x / root;
    }
  }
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

}  // namespace

/// Everything one solve needs, sized for the largest tree seen so far and reused.
struct TreeIpmQpSolver::Workspace {
  using Vectors = std::vector<double>[kComponents];

  // tree shape (m, N, d) of the last setup; nodes = d + m(N − d)
  int m = -1, n = -1, d = -1, nodes = 0;
  double dt = -1.0;
  double rho = 0.0;
  std::vector<int> parent;  // -1: the fixed initial state
  Eigen::Matrix3d a;        // x_{k+1} = a x_k + b j_k
  Eigen::Vector3d b;
  Eigen::RowVector3d pin_gain;  // jerk that keeps s_{k+1} fixed: j = pin_gain·x_k + Δ/b_s
  Eigen::Matrix3d pin_a;        // a + b·pin_gain: the dynamics with that jerk

  std::vector<double> cost_diag[kComponents];  // Hessian diagonal of the cost
  std::vector<double> cost_lin[kComponents];   // gradient of the cost at zero
  std::vector<double> y[kComponents];          // primal iterate
  std::vector<double> dy[kComponents];         // primal step
  std::vector<double> grad[kComponents];       // ∇cost − Σσz
  std::vector<double> hdiag[kComponents];      // Newton Hessian diagonal (cost + bounds)
  std::vector<double> lin[kComponents];        // Newton linear term
  std::vector<double> model_grad[kComponents];  // gradient of the Newton model at the step
  std::vector<double> ddy[kComponents];         // refinement of the step
  std::vector<char> pinned;                    // s of the node is fixed (zero-width corridor)
  std::vector<double> pin, pin_res;            // its value and pin − s
  SideGroup side[kGroups];

  // Riccati per node: P (cost-to-go Hessian of the subtree), S = G + BᵀPB, M = AᵀPB and
  // the jerk law Δj = k + K·Δx_parent
  std::vector<Eigen::Matrix3d> p_mat;
  std::vector<Eigen::Vector3d> m_vec, gain, p_vec, adj;
  std::vector<double> s_inv, k_ff;

  void Reserve(int count);
  int Node(int i, int k) const { return k <= d ? k - 1 : d + i * (n - d) + (k - d - 1); }
  void SetShape(int branches, int steps, int decision, double step_dt);
  void Load(const MultiFutureQp& qp);
  void Initialize(const MultiFutureQp& qp);
  double Residuals(double& primal, double& dual, double& scale);
  void Factor();
  void Direction(double target_mu, bool corrector, double scale);
  void Riccati(const Vectors& l, bool with_pins, Vectors& out);
  double ModelResidual();
  double ReducedGradient(const Vectors& g);
  double MaxStep() const;
  double PredictedMu(double alpha);
  void Step(double alpha);
  void Simulate(const MultiFutureQp& qp, std::vector<BranchTrajectory>& out) const;
};

void TreeIpmQpSolver::Workspace::Reserve(int count) {
  if (static_cast<int>(parent.size()) >= count) return;
  parent.resize(count);
  for (int c = 0; c < kComponents; ++c) {
    for (std::vector<double>* v :
         {&cost_diag[c], &cost_lin[c], &y[c], &dy[c], &grad[c], &hdiag[c], &lin[c],
          &model_grad[c], &ddy[c]}) {
      v->resize(count);
    }
  }
  pinned.resize(count);
  pin.resize(count);
  pin_res.resize(count);
  for (SideGroup& g : side) g.Reserve(count);
  p_mat.resize(count);
  m_vec.resize(count);
  gain.resize(count);
  p_vec.resize(count);
  adj.resize(count);
  s_inv.resize(count);
  k_ff.resize(count);
}

void TreeIpmQpSolver::Workspace::SetShape(int branches, int steps, int decision,
                                          double step_dt) {
  if (branches != m || steps != n || decision != d) {
    m = branches;
    n = steps;
    d = decision;
    nodes = d + m * (n - d);
    Reserve(nodes);
    for (int k = 1; k <= d; ++k) parent[k - 1] = k - 2;
    for (int i = 0; i < m; ++i) {
      for (int k = d + 1; k <= n; ++k) parent[Node(i, k)] = k == d + 1 ? d - 1 : Node(i, k - 1);
    }
  }
  if (step_dt != dt) {
    dt = step_dt;
    a << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
    b << dt * dt * dt / 6, dt * dt / 2, dt;
    pin_gain = -a.row(0) / b(0);
    pin_a = a + b * pin_gain;
  }
}

void TreeIpmQpSolver::Workspace::Load(const MultiFutureQp& qp) {
  const Weights& wt = qp.weights;
  const Limits& lim = qp.limits;
  double total = 0.0;
  for (const QpBranch& br : qp.branches) total += br.probability;
  for (int node = 0; node < nodes; ++node) {
    // the trunk carries every branch: weight Σp and the intersection of the corridors
    const bool trunk = node < d;
    const int k = trunk ? node + 1 : d + 1 + (node - d) % (n - d);
    const int branch = trunk ? -1 : (node - d) / (n - d);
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
    cost_diag[0][node] = 0.0;
    cost_diag[1][node] = 2 * p * wt.w_v;
    cost_diag[2][node] = 2 * p * wt.w_a;
    cost_diag[3][node] = 2 * p * wt.w_j;
    cost_lin[0][node] = k == n ? -p * wt.w_s : 0.0;
    cost_lin[1][node] = -2 * p * wt.w_v * wt.v_ref;
    cost_lin[2][node] = 0.0;
    cost_lin[3][node] = 0.0;
    pinned[node] = std::abs(hi - lo) <= kPinWidth;
    pin[node] = pinned[node] ? 0.5 * (lo + hi) : 0.0;
    const double bounds[kGroups] = {lo, hi, 0.0, lim.v_max, lim.a_min, lim.a_max, lim.j_min,
                                    lim.j_max};
    for (int g = 0; g < kGroups; ++g) {
      const bool active = std::isfinite(bounds[g]) && !(g < 2 && pinned[node]);
      side[g].bound[node] = active ? bounds[g] : 0.0;
      side[g].mask[node] = active ? 1.0 : 0.0;
    }
  }
}

void TreeIpmQpSolver::Workspace::Initialize(const MultiFutureQp& qp) {
  // coast at zero jerk from the initial state; the elastic slacks make any point interior
  const Eigen::Vector3d x0(qp.initial.s, qp.initial.v, qp.initial.a);
  for (int node = 0; node < nodes; ++node) {
    const int par = parent[node];
    const Eigen::Vector3d x =
        a * (par < 0 ? x0 : Eigen::Vector3d(y[0][par], y[1][par], y[2][par]));
    for (int c = 0; c < 3; ++c) y[c][node] = x(c);
    y[3][node] = 0.0;
  }
  const double mu = kInitialMuPerPenalty * rho;
  for (int g = 0; g < kGroups; ++g) {
    SideGroup& sg = side[g];
    const double sigma = Sign(g);
    const double* yc = y[ComponentOf(g)].data();
    for (int i = 0; i < nodes; ++i) {
      if (sg.mask[i] == 0.0) {
        // unused: benign values that the mask keeps out of every sum and step
        sg.w[i] = sg.z[i] = sg.e[i] = sg.f[i] = 1.0;
        continue;
      }
      CentredSide(sigma * (yc[i] - sg.bound[i]), mu, rho, sg.w[i], sg.z[i], sg.e[i], sg.f[i]);
    }
  }
}

// Returns the mean complementarity. Sets primal to the largest bound-row, elastic and pin
// residual, and dual to the reduced gradient (stationarity with the dynamics and pins
// eliminated by the adjoint recursion) relative to the size of the multipliers.
double TreeIpmQpSolver::Workspace::Residuals(double& primal, double& dual, double& scale) {
  for (int c = 0; c < kComponents; ++c) {
    for (int i = 0; i < nodes; ++i) grad[c][i] = cost_diag[c][i] * y[c][i] + cost_lin[c][i];
  }
  double comp = 0.0, active = 0.0;
  primal = 0.0;
  for (int g = 0; g < kGroups; ++g) {
    SideGroup& sg = side[g];
    const double sigma = Sign(g);
    const double* yc = y[ComponentOf(g)].data();
    double* gc = grad[ComponentOf(g)].data();
    for (int i = 0; i < nodes; ++i) {
      const double mk = sg.mask[i];
      sg.rc[i] = mk * (sigma * (yc[i] - sg.bound[i]) + sg.e[i] - sg.w[i]);
      sg.rf[i] = mk * (rho - sg.z[i] - sg.f[i]);
      gc[i] -= mk * sigma * sg.z[i];
      comp += mk * (sg.w[i] * sg.z[i] + sg.e[i] * sg.f[i]);
      active += mk;
      primal = std::max({primal, std::abs(sg.rc[i]), std::abs(sg.rf[i]) / rho});
    }
  }
  scale = 1.0;
  for (int c = 0; c < kComponents; ++c) {
    for (int i = 0; i < nodes; ++i) {
      scale = std::max(scale, std::abs(grad[c][i] - cost_diag[c][i] * y[c][i] - cost_lin[c][i]));
    }
  }
  for (int i = 0; i < nodes; ++i) {
    pin_res[i] = pinned[i] ? pin[i] - y[0][i] : 0.0;
    primal = std::max(primal, std::abs(pin_res[i]));
  }
  dual = ReducedGradient(grad) / scale;
  return active > 0.0 ? comp / (2 * active) : 0.0;
}

void TreeIpmQpSolver::Workspace::Factor() {
  for (int c = 0; c < kComponents; ++c) {
    std::copy(cost_diag[c].begin(), cost_diag[c].begin() + nodes, hdiag[c].begin());
  }
  for (int g = 0; g < kGroups; ++g) {
    SideGroup& sg = side[g];
    double* h = hdiag[ComponentOf(g)].data();
    for (int i = 0; i < nodes; ++i) {
      sg.inv_w[i] = 1.0 / sg.w[i];
      sg.inv_z[i] = 1.0 / sg.z[i];
      sg.inv_e[i] = 1.0 / sg.e[i];
      sg.inv_f[i] = 1.0 / sg.f[i];
      // the eliminated pair (w, e) acts on Y like two springs in series
      sg.cond[i] = sg.mask[i] / (sg.e[i] * sg.inv_f[i] + sg.w[i] * sg.inv_z[i]);
      h[i] += sg.cond[i];
    }
  }
  // Riccati over the tree: children (higher index) before parents, the Schur complement
  // of every edge added to its parent's P (branch chains first, then the trunk)
  for (int i = 0; i < nodes; ++i) {
    p_mat[i].setZero();
    p_mat[i].diagonal() << hdiag[0][i], hdiag[1][i], hdiag[2][i];
  }
  for (int i = nodes - 1; i >= 0; --i) {
    const int par = parent[i];
    const Eigen::Matrix3d lt = SemidefiniteCholesky(p_mat[i]).transpose();
    if (pinned[i]) {
      // the pin fixes the jerk: the parent sees Pᵢ through pin_a plus the jerk cost G·KᵀK
      gain[i] = pin_gain.transpose();
      if (par >= 0) {
        const Eigen::Matrix3d w = lt * pin_a;
        p_mat[par].noalias() += w.transpose() * w + hdiag[3][i] * gain[i] * gain[i].transpose();
      }
      continue;
    }
    // square-root form: with P = LLᵀ, Z = [√G 0; LᵀB LᵀA] has ZᵀZ = [S Mᵀ; M AᵀPA]; one
    // Householder reflection of Z's first column leaves W with WᵀW = AᵀPA − MMᵀ/S, so the
    // Schur complement is formed without cancelling huge barrier terms against each other
    const Eigen::Vector3d ltb = lt * b;
    const Eigen::Matrix3d lta = lt * a;
    const double s = hdiag[3][i] + ltb.squaredNorm();
    s_inv[i] = 1.0 / s;
    m_vec[i].noalias() = lta.transpose() * ltb;
    gain[i] = -s_inv[i] * m_vec[i];
    if (par < 0) continue;
    // reflector v = [√G; LᵀB] + β e₁ with β = √S, so vᵀv = 2β(β + √G)
    const double beta = std::sqrt(s);
    const double tau = 1.0 / (beta * (std::sqrt(hdiag[3][i]) + beta));
    const Eigen::Matrix3d w = lta - (tau * ltb) * m_vec[i].transpose();
    p_mat[par].noalias() += w.transpose() * w;
  }
}

// Newton direction for the current factorization. Predictor: complementarity target 0;
// corrector: target_mu plus Mehrotra's second-order term from the stored affine step.
void TreeIpmQpSolver::Workspace::Direction(double target_mu, bool corrector, double scale) {
  for (int c = 0; c < kComponents; ++c) {
    std::copy(grad[c].begin(), grad[c].begin() + nodes, lin[c].begin());
  }
  for (int g = 0; g < kGroups; ++g) {
    SideGroup& sg = side[g];
    const double sigma = Sign(g);
    double* l = lin[ComponentOf(g)].data();
    for (int i = 0; i < nodes; ++i) {
      double rwz = sg.w[i] * sg.z[i];
      double ref = sg.e[i] * sg.f[i];
      if (corrector) {
        rwz += sg.cwz[i] - target_mu;
        ref += sg.cef[i] - target_mu;
      }
      sg.rwz[i] = rwz;
      sg.ref[i] = ref;
      sg.rhs[i] = -sg.rc[i] + (ref + sg.e[i] * sg.rf[i]) * sg.inv_f[i] - rwz * sg.inv_z[i];
      l[i] -= sigma * sg.cond[i] * sg.rhs[i];
    }
  }
  Riccati(lin, true, dy);
  // one step of iterative refinement where roundoff (barrier terms far beyond the cost's
  // scale) left the step short of solving its own model
  if (ModelResidual() > kRefineTolerance * scale) {
    Riccati(model_grad, false, ddy);
    for (int c = 0; c < kComponents; ++c) {
      for (int i = 0; i < nodes; ++i) dy[c][i] += ddy[c][i];
    }
  }
  for (int g = 0; g < kGroups; ++g) {
    SideGroup& sg = side[g];
    const double sigma = Sign(g);
    const double* dyc = dy[ComponentOf(g)].data();
    for (int i = 0; i < nodes; ++i) {
      const double mk = sg.mask[i];
      const double dz = sg.cond[i] * (sg.rhs[i] - sigma * dyc[i]);
      const double df = sg.rf[i] - dz;
      sg.dz[i] = mk * dz;
      sg.df[i] = mk * df;
      sg.dw[i] = -mk * (sg.rwz[i] + sg.w[i] * dz) * sg.inv_z[i];
      sg.de[i] = -mk * (sg.ref[i] + sg.e[i] * df) * sg.inv_f[i];
    }
  }
}

// Riccati solve of the Newton model ½ΔᵀHΔ + lᵀΔ with the current factor: backward for the
// feedforward jerks, forward from the fixed initial state (its step is zero). Pins move s
// by pin_res when with_pins, else they hold it.
void TreeIpmQpSolver::Workspace::Riccati(const Vectors& l, bool with_pins, Vectors& out) {
  for (int i = 0; i < nodes; ++i) p_vec[i] = Eigen::Vector3d(l[0][i], l[1][i], l[2][i]);
  for (int i = nodes - 1; i >= 0; --i) {
    const int par = parent[i];
    if (pinned[i]) {
      k_ff[i] = with_pins ? pin_res[i] / b(0) : 0.0;
      if (par >= 0) {
        const Eigen::Vector3d dx = b * k_ff[i];  // the step of x_i when x_parent stays
        p_vec[par] += pin_a.transpose() * (p_mat[i] * dx + p_vec[i]) +
                      gain[i] * (hdiag[3][i] * k_ff[i] + l[3][i]);
      }
      continue;
    }
    k_ff[i] = -(l[3][i] + b.dot(p_vec[i])) * s_inv[i];
    if (par >= 0) p_vec[par] += a.transpose() * p_vec[i] + m_vec[i] * k_ff[i];
  }
  for (int i = 0; i < nodes; ++i) {
    const int par = parent[i];
    Eigen::Vector3d dxp = Eigen::Vector3d::Zero();
    if (par >= 0) dxp = Eigen::Vector3d(out[0][par], out[1][par], out[2][par]);
    const double du = k_ff[i] + gain[i].dot(dxp);
    const Eigen::Vector3d dx = a * dxp + b * du;
    out[0][i] = dx(0);
    out[1][i] = dx(1);
    out[2][i] = dx(2);
    out[3][i] = du;
  }
}

// Reduced gradient (max norm) of the Newton model at the step dy; leaves the model's
// gradient HΔ + l in model_grad.
double TreeIpmQpSolver::Workspace::ModelResidual() {
  for (int c = 0; c < kComponents; ++c) {
    for (int i = 0; i < nodes; ++i) model_grad[c][i] = hdiag[c][i] * dy[c][i] + lin[c][i];
  }
  return ReducedGradient(model_grad);
}

// Max-norm of the gradient g projected on the dynamics (and pins) by the adjoint recursion.
double TreeIpmQpSolver::Workspace::ReducedGradient(const Vectors& g) {
  double worst = 0.0;
  for (int i = 0; i < nodes; ++i) adj[i] = Eigen::Vector3d(g[0][i], g[1][i], g[2][i]);
  for (int i = nodes - 1; i >= 0; --i) {
    const int par = parent[i];
    if (pinned[i]) {
      // the jerk is a function of the parent state: j = pin_gain·x_parent + const
      if (par >= 0) adj[par] += pin_a.transpose() * adj[i] + pin_gain.transpose() * g[3][i];
    } else {
      worst = std::max(worst, std::abs(g[3][i] + b.dot(adj[i])));
      if (par >= 0) adj[par] += a.transpose() * adj[i];
    }
  }
  return worst;
}

// Largest step in (0, 1] that keeps every slack and dual positive (fraction to boundary).
double TreeIpmQpSolver::Workspace::MaxStep() const {
  double worst = 0.0;
  for (int g = 0; g < kGroups; ++g) {
    const SideGroup& sg = side[g];
    for (int i = 0; i < nodes; ++i) {
      worst = std::max({worst, -sg.dw[i] * sg.inv_w[i], -sg.dz[i] * sg.inv_z[i],
                        -sg.de[i] * sg.inv_e[i], -sg.df[i] * sg.inv_f[i]});
    }
  }
  return worst > kStepFraction ? kStepFraction / worst : 1.0;
}

// Mean complementarity after a step alpha along the current direction; also stores the
// direction's cross products for Mehrotra's corrector.
double TreeIpmQpSolver::Workspace::PredictedMu(double alpha) {
  // the second-order term scaled by the affine step: at full size it overshoots (and can
  // cycle) when a short affine step shows the linearization is poor
  const double corr_scale = alpha;
  double comp = 0.0, active = 0.0;
  for (int g = 0; g < kGroups; ++g) {
    SideGroup& sg = side[g];
    for (int i = 0; i < nodes; ++i) {
      const double mk = sg.mask[i];
      comp += mk * ((sg.w[i] + alpha * sg.dw[i]) * (sg.z[i] + alpha * sg.dz[i]) +
                    (sg.e[i] + alpha * sg.de[i]) * (sg.f[i] + alpha * sg.df[i]));
      active += mk;
      sg.cwz[i] = corr_scale * sg.dw[i] * sg.dz[i];
      sg.cef[i] = corr_scale * sg.de[i] * sg.df[i];
    }
  }
  return active > 0.0 ? comp / (2 * active) : 0.0;
}

void TreeIpmQpSolver::Workspace::Step(double alpha) {
  for (int c = 0; c < kComponents; ++c) {
    for (int i = 0; i < nodes; ++i) y[c][i] += alpha * dy[c][i];
  }
  for (int g = 0; g < kGroups; ++g) {
    SideGroup& sg = side[g];
    for (int i = 0; i < nodes; ++i) {
      sg.w[i] += alpha * sg.dw[i];
      sg.z[i] += alpha * sg.dz[i];
      sg.e[i] += alpha * sg.de[i];
      sg.f[i] += alpha * sg.df[i];
    }
  }
}

void TreeIpmQpSolver::Workspace::Simulate(const MultiFutureQp& qp,
                                          std::vector<BranchTrajectory>& out) const {
  const Limits& lim = qp.limits;
  out.resize(qp.branches.size());
  for (int i = 0; i < m; ++i) {
    BranchTrajectory& br = out[i];
    br.s.resize(n + 1);
    br.v.resize(n + 1);
    br.a.resize(n + 1);
    br.j.resize(n);
    br.s[0] = qp.initial.s;
    br.v[0] = qp.initial.v;
    br.a[0] = qp.initial.a;
    // exact dynamics from the jerks (clipped to their limits), so only bounds can be off
    for (int k = 0; k < n; ++k) {
      const double j = std::min(std::max(y[3][Node(i, k + 1)], lim.j_min), lim.j_max);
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
  bool converged = false;
  int iter = 0;
  for (;; ++iter) {
    double primal = 0.0, dual = 0.0, scale = 1.0;
    const double mu = ws.Residuals(primal, dual, scale);
    // with multipliers of size λ the barrier curvature λ²/μ must stay far from 1/ε, so
    // large multipliers (an infeasible problem's are near ρ) end the descent earlier
    const double mu_target = std::max(options_.mu_tolerance, kCurvatureFloor * scale * scale);
    if (mu <= mu_target && primal <= kPrimalTolerance && dual <= options_.dual_tolerance) {
      converged = true;
      break;
    }
    if (iter >= options_.max_iterations) break;
    ws.Factor();
    // Mehrotra predictor: the affine-scaling step and the complementarity it would reach
    ws.Direction(0.0, false, scale);
    const double mu_aff = ws.PredictedMu(ws.MaxStep());
    const double ratio = std::min(1.0, mu_aff / mu);
    // corrector: centring σμ with σ = (μ_aff/μ)³ plus the (scaled) second-order term
    ws.Direction(ratio * ratio * ratio * mu, true, scale);
    const double alpha = ws.MaxStep();
    ws.Step(alpha);
  }
  solution.iterations = iter;
  if (!converged) {
    solution.status = QpStatus::kIterationLimit;
    return solution;
  }
  ws.Simulate(problem, solution.branches);
  // the elastic optimum breaks a bound only when no trajectory meets them all
  if (MaxViolation(problem, solution.branches) > kQpFeasibilityTol) {
    solution.status = QpStatus::kInfeasible;
    solution.branches.clear();
    return solution;
  }
  solution.status = QpStatus::kOptimal;
  solution.cost = TreeCost(problem, solution.branches);
  return solution;
}

}  // namespace ddp::planner
