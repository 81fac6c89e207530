#include "planner/qp/ipopt/ipopt_qp_solver.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "planner/qp/qp_verify.h"

namespace ddp::planner {

namespace {

// Ipopt's default "no bound" magnitude (nlp_lower_bound_inf / nlp_upper_bound_inf).
constexpr double kIpoptInf = 1e19;

double ClampInf(double bound) { return std::clamp(bound, -kIpoptInf, kIpoptInf); }

/// The scenario tree flattened: trunk nodes at steps 1..d, then each branch's chain of
/// steps d+1..N. Step 0 is the fixed initial state and is not a node.
struct TreeLayout {
  std::vector<int> parent;     // node index, or -1 for the initial state
  std::vector<int> step;       // step k of the node
  std::vector<double> weight;  // Σp for the trunk, p_i on branch i
  std::vector<double> lb, ub;  // s corridor (the trunk keeps every branch's)
  std::vector<bool> leaf;      // the node is at step N

  explicit TreeLayout(const MultiFutureQp& qp) {
    const int n = qp.horizon.steps;
    const int d = qp.decision_step;
    double total = 0.0;
    for (const QpBranch& b : qp.branches) total += b.probability;
    for (int k = 1; k <= d; ++k) {
      double lo = -std::numeric_limits<double>::infinity();
      double hi = std::numeric_limits<double>::infinity();
      for (const QpBranch& b : qp.branches) {
        lo = std::max(lo, b.lb[k]);
        hi = std::min(hi, b.ub[k]);
      }
      Add(k == 1 ? -1 : k - 2, k, total, lo, hi, k == n);
    }
    for (const QpBranch& b : qp.branches) {
      for (int k = d + 1; k <= n; ++k) {
        const int par = k == d + 1 ? d - 1 : static_cast<int>(parent.size()) - 1;
        Add(par, k, b.probability, b.lb[k], b.ub[k], k == n);
      }
    }
  }

  /// Index of branch i's node at step k ≥ 1.
  int Node(const MultiFutureQp& qp, int i, int k) const {
    const int d = qp.decision_step;
    if (k <= d) return k - 1;
    return d + i * (qp.horizon.steps - d) + (k - d - 1);
  }

  int size() const { return static_cast<int>(parent.size()); }

 private:
  void Add(int par, int k, double w, double lo, double hi, bool is_leaf) {
    parent.push_back(par);
    step.push_back(k);
    weight.push_back(w);
    lb.push_back(lo);
    ub.push_back(hi);
    leaf.push_back(is_leaf);
  }
};

/// The QP as an Ipopt TNLP. Variables of node i: x[4i..4i+3] = s, v, a and the jerk on the
/// edge into it; constraints g[3i..3i+2] = the dynamics of that edge.
class TreeTnlp final : public Ipopt::TNLP {
 public:
  TreeTnlp(const MultiFutureQp& qp, const TreeLayout& tree) : qp_(qp), tree_(tree) {
    const JerkStepCoefficients c = JerkStepCoefficients::For(qp.horizon.dt);
    c1_ = c.dt;
    c2_ = c.dt2;
    c3_ = c.dt3;
  }

  Ipopt::SolverReturn status() const { return status_; }
  const std::vector<double>& x() const { return x_; }
  /// Largest dynamics residual at the final point.
  double constraint_violation() const { return constraint_violation_; }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    const int nodes = tree_.size();
    n = 4 * nodes;
    m = 3 * nodes;
    int jac = 0;
    for (int i = 0; i < nodes; ++i) jac += tree_.parent[i] < 0 ? 6 : 12;
    nnz_jac_g = jac;
    nnz_h_lag = 3 * nodes;  // diagonal of v, a and j
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index /*n*/, Ipopt::Number* x_l, Ipopt::Number* x_u,
                       Ipopt::Index /*m*/, Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    const Limits& lim = qp_.limits;
    const EgoState& x0 = qp_.initial;
    for (int i = 0; i < tree_.size(); ++i) {
      x_l[4 * i] = ClampInf(tree_.lb[i]);
      x_u[4 * i] = ClampInf(tree_.ub[i]);
      x_l[4 * i + 1] = 0.0;
      x_u[4 * i + 1] = lim.v_max;
      x_l[4 * i + 2] = lim.a_min;
      x_u[4 * i + 2] = lim.a_max;
      x_l[4 * i + 3] = lim.j_min;
      x_u[4 * i + 3] = lim.j_max;
      // edges out of the fixed initial state carry its contribution on the right-hand side
      double rs = 0.0, rv = 0.0, ra = 0.0;
      if (tree_.parent[i] < 0) {
        rs = x0.s + c1_ * x0.v + c2_ * x0.a;
        rv = x0.v + c1_ * x0.a;
        ra = x0.a;
      }
      g_l[3 * i] = g_u[3 * i] = rs;
      g_l[3 * i + 1] = g_u[3 * i + 1] = rv;
      g_l[3 * i + 2] = g_u[3 * i + 2] = ra;
    }
    return true;
  }

  bool get_starting_point(Ipopt::Index /*n*/, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* /*z_L*/, Ipopt::Number* /*z_U*/, Ipopt::Index /*m*/,
                          bool init_lambda, Ipopt::Number* /*lambda*/) override {
    if (!init_x || init_z || init_lambda) return false;
    // coast at zero jerk from the initial state; Ipopt pushes the point inside the bounds
    for (int i = 0; i < tree_.size(); ++i) {
      const int p = tree_.parent[i];
      const double s = p < 0 ? qp_.initial.s : x[4 * p];
      const double v = p < 0 ? qp_.initial.v : x[4 * p + 1];
      const double a = p < 0 ? qp_.initial.a : x[4 * p + 2];
      x[4 * i] = s + c1_ * v + c2_ * a;
      x[4 * i + 1] = v + c1_ * a;
      x[4 * i + 2] = a;
      x[4 * i + 3] = 0.0;
    }
    return true;
  }

  bool eval_f(Ipopt::Index /*n*/, const Ipopt::Number* x, bool /*new_x*/,
              Ipopt::Number& obj_value) override {
    const Weights& w = qp_.weights;
    double f = 0.0;
    for (int i = 0; i < tree_.size(); ++i) {
      const double dv = x[4 * i + 1] - w.v_ref;
      const double a = x[4 * i + 2];
      const double j = x[4 * i + 3];
      double c = w.w_v * dv * dv + w.w_a * a * a + w.w_j * j * j;
      if (tree_.leaf[i]) c -= w.w_s * x[4 * i];
      f += tree_.weight[i] * c;
    }
    obj_value = f;
    return true;
  }

  bool eval_grad_f(Ipopt::Index /*n*/, const Ipopt::Number* x, bool /*new_x*/,
                   Ipopt::Number* grad_f) override {
    const Weights& w = qp_.weights;
    for (int i = 0; i < tree_.size(); ++i) {
      const double p = tree_.weight[i];
      grad_f[4 * i] = tree_.leaf[i] ? -p * w.w_s : 0.0;
      grad_f[4 * i + 1] = 2 * p * w.w_v * (x[4 * i + 1] - w.v_ref);
      grad_f[4 * i + 2] = 2 * p * w.w_a * x[4 * i + 2];
      grad_f[4 * i + 3] = 2 * p * w.w_j * x[4 * i + 3];
    }
    return true;
  }

  bool eval_g(Ipopt::Index /*n*/, const Ipopt::Number* x, bool /*new_x*/, Ipopt::Index /*m*/,
              Ipopt::Number* g) override {
    for (int i = 0; i < tree_.size(); ++i) {
      const int p = tree_.parent[i];
      const double j = x[4 * i + 3];
      double ps = 0.0, pv = 0.0, pa = 0.0;
      if (p >= 0) {
        ps = x[4 * p];
        pv = x[4 * p + 1];
        pa = x[4 * p + 2];
      }
      g[3 * i] = x[4 * i] - ps - c1_ * pv - c2_ * pa - c3_ * j;
      g[3 * i + 1] = x[4 * i + 1] - pv - c1_ * pa - c2_ * j;
      g[3 * i + 2] = x[4 * i + 2] - pa - c1_ * j;
    }
    return true;
  }

  bool eval_jac_g(Ipopt::Index /*n*/, const Ipopt::Number* /*x*/, bool /*new_x*/,
                  Ipopt::Index /*m*/, Ipopt::Index /*nele_jac*/, Ipopt::Index* i_row,
                  Ipopt::Index* j_col, Ipopt::Number* values) override {
    int e = 0;
    auto put = [&](int row, int col, double value) {
      if (values == nullptr) {
        i_row[e] = row;
        j_col[e] = col;
      } else {
        values[e] = value;
      }
      ++e;
    };
    for (int i = 0; i < tree_.size(); ++i) {
      const int p = tree_.parent[i];
      const int rs = 3 * i, rv = 3 * i + 1, ra = 3 * i + 2;
      put(rs, 4 * i, 1.0);
      put(rs, 4 * i + 3, -c3_);
      put(rv, 4 * i + 1, 1.0);
      put(rv, 4 * i + 3, -c2_);
      put(ra, 4 * i + 2, 1.0);
      put(ra, 4 * i + 3, -c1_);
      if (p >= 0) {
        put(rs, 4 * p, -1.0);
        put(rs, 4 * p + 1, -c1_);
        put(rs, 4 * p + 2, -c2_);
        put(rv, 4 * p + 1, -1.0);
        put(rv, 4 * p + 2, -c1_);
        put(ra, 4 * p + 2, -1.0);
      }
    }
    return true;
  }

  bool eval_h(Ipopt::Index /*n*/, const Ipopt::Number* /*x*/, bool /*new_x*/,
              Ipopt::Number obj_factor, Ipopt::Index /*m*/, const Ipopt::Number* /*lambda*/,
              bool /*new_lambda*/, Ipopt::Index /*nele_hess*/, Ipopt::Index* i_row,
              Ipopt::Index* j_col, Ipopt::Number* values) override {
    const Weights& w = qp_.weights;
    for (int i = 0; i < tree_.size(); ++i) {
      if (values == nullptr) {
        for (int c = 0; c < 3; ++c) i_row[3 * i + c] = j_col[3 * i + c] = 4 * i + 1 + c;
      } else {
        const double p = 2 * obj_factor * tree_.weight[i];
        values[3 * i] = p * w.w_v;
        values[3 * i + 1] = p * w.w_a;
        values[3 * i + 2] = p * w.w_j;
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* /*z_L*/, const Ipopt::Number* /*z_U*/, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* /*lambda*/,
                         Ipopt::Number /*obj_value*/, const Ipopt::IpoptData* /*ip_data*/,
                         Ipopt::IpoptCalculatedQuantities* /*ip_cq*/) override {
    status_ = status;
    x_.assign(x, x + n);
    std::vector<double> g_l(m), g_u(m), x_l(n), x_u(n);
    get_bounds_info(n, x_l.data(), x_u.data(), m, g_l.data(), g_u.data());
    constraint_violation_ = 0.0;
    for (int r = 0; r < m; ++r) {
      constraint_violation_ = std::max(constraint_violation_, std::abs(g[r] - g_l[r]));
    }
  }

 private:
  const MultiFutureQp& qp_;
  const TreeLayout& tree_;
  double c1_, c2_, c3_;  // dt, dt²/2, dt³/6
  Ipopt::SolverReturn status_ = Ipopt::UNASSIGNED;
  std::vector<double> x_;
  double constraint_violation_ = std::numeric_limits<double>::infinity();
};

/// True when some bound pair is inverted, which no trajectory can meet.
bool HasInvertedBounds(const MultiFutureQp& qp, const TreeLayout& tree) {
  const Limits& l = qp.limits;
  if (l.v_max < 0.0 || l.a_min > l.a_max || l.j_min > l.j_max) return true;
  for (int i = 0; i < tree.size(); ++i) {
    if (tree.lb[i] > tree.ub[i]) return true;
  }
  return false;
}

}  // namespace

struct IpoptQpSolver::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
};

IpoptQpSolver::IpoptQpSolver() : impl_(std::make_unique<Impl>()) {
  impl_->app = IpoptApplicationFactory();
  Ipopt::IpoptApplication& app = *impl_->app;
  Ipopt::OptionsList& o = *app.Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");
  // tight tolerances: this backend is the reference the fast one is tested against
  o.SetNumericValue("tol", 1e-10);
  o.SetNumericValue("dual_inf_tol", 1e-9);
  o.SetNumericValue("constr_viol_tol", 1e-10);
  o.SetNumericValue("compl_inf_tol", 1e-10);
  o.SetNumericValue("acceptable_tol", 1e-8);
  o.SetNumericValue("acceptable_constr_viol_tol", 1e-9);
  o.SetIntegerValue("max_iter", 1000);
  // bounds exactly as given, so an interior answer meets them (no 1e-8 relaxation)
  o.SetNumericValue("bound_relax_factor", 0.0);
  o.SetStringValue("hessian_constant", "yes");
  o.SetStringValue("jac_c_constant", "yes");
  o.SetStringValue("jac_d_constant", "yes");
  o.SetStringValue("mu_strategy", "monotone");
  // an empty file name: a stray ./ipopt.opt must not override the options above
  if (app.Initialize("") != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("ipopt: initialization failed");
  }
}

IpoptQpSolver::~IpoptQpSolver() = default;

QpSolution IpoptQpSolver::Solve(const MultiFutureQp& problem) {
  ValidateQp(problem);
  const TreeLayout tree(problem);
  QpSolution solution;
  if (HasInvertedBounds(problem, tree)) {
    solution.status = QpStatus::kInfeasible;
    return solution;
  }
  Ipopt::SmartPtr<TreeTnlp> tnlp = new TreeTnlp(problem, tree);
  const Ipopt::ApplicationReturnStatus rc = impl_->app->OptimizeTNLP(GetRawPtr(tnlp));
  Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = impl_->app->Statistics();
  if (IsValid(stats)) solution.iterations = stats->IterationCount();

  switch (rc) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level:
      break;
    case Ipopt::Infeasible_Problem_Detected:
      solution.status = QpStatus::kInfeasible;
      return solution;
    case Ipopt::Restoration_Failed:
      // the constraints are linear, so a failed restoration far from feasibility is a verdict
      solution.status = tnlp->constraint_violation() > kQpFeasibilityTol
                            ? QpStatus::kInfeasible
                            : QpStatus::kNumericalError;
      return solution;
    case Ipopt::Maximum_Iterations_Exceeded:
      solution.status = QpStatus::kIterationLimit;
      return solution;
    default:
      solution.status = QpStatus::kNumericalError;
      return solution;
  }

  const int n = problem.horizon.steps;
  const std::vector<double>& x = tnlp->x();
  solution.branches.resize(problem.branches.size());
  for (size_t i = 0; i < problem.branches.size(); ++i) {
    BranchTrajectory& b = solution.branches[i];
    b = BranchTrajectory::Starting(problem.initial, n);
    for (int k = 1; k <= n; ++k) {
      const int node = tree.Node(problem, static_cast<int>(i), k);
      b.s[k] = x[4 * node];
      b.v[k] = x[4 * node + 1];
      b.a[k] = x[4 * node + 2];
      b.j[k - 1] = x[4 * node + 3];
    }
  }
  // Ipopt said solved: a violation here is a numerical failure, not infeasibility
  FinishVerified(problem, QpStatus::kNumericalError, &solution);
  return solution;
}

}  // namespace ddp::planner
