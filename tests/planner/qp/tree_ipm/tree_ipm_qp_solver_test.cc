#include "planner/qp/tree_ipm/tree_ipm_qp_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>

#if DDPLAN_WITH_IPOPT
#include "planner/qp/ipopt/ipopt_qp_solver.h"
#endif
#include "planner/qp/qp_registry.h"
#include "planner/qp/qp_verify.h"
#include "tests/planner/qp_test_problems.h"

namespace ddp::planner {
namespace {

using testing::AddStop;
using testing::FreeProblem;
using testing::kInf;
using testing::RandomProblem;

// Largest bound, dynamics or trunk violation, recomputed here without qp_verify so the
// check does not share code with what the solver itself calls.
double IndependentViolation(const MultiFutureQp& qp, const QpSolution& sol) {
  const int n = qp.horizon.steps;
  const double dt = qp.horizon.dt;
  const Limits& l = qp.limits;
  double worst = 0.0;
  auto outside = [&worst](double x, double lo, double hi) {
    if (x < lo) worst = std::max(worst, lo - x);
    if (x > hi) worst = std::max(worst, x - hi);
    if (std::isnan(x)) worst = kInf;
  };
  if (sol.branches.size() != qp.branches.size()) return kInf;
  for (size_t i = 0; i < qp.branches.size(); ++i) {
    const BranchTrajectory& b = sol.branches[i];
    if (b.s.size() != n + 1 || b.v.size() != n + 1 || b.a.size() != n + 1 || b.j.size() != n) {
      return kInf;
    }
    outside(b.s[0], qp.initial.s, qp.initial.s);
    outside(b.v[0], qp.initial.v, qp.initial.v);
    outside(b.a[0], qp.initial.a, qp.initial.a);
    for (int k = 1; k <= n; ++k) {
      const double j = b.j[k - 1];
      outside(j, l.j_min, l.j_max);
      const double s =
          b.s[k - 1] + dt * b.v[k - 1] + dt * dt * b.a[k - 1] / 2 + dt * dt * dt * j / 6;
      const double v = b.v[k - 1] + dt * b.a[k - 1] + dt * dt * j / 2;
      const double a = b.a[k - 1] + dt * j;
      outside(b.s[k], s, s);
      outside(b.v[k], v, v);
      outside(b.a[k], a, a);
      outside(b.s[k], qp.branches[i].lb[k], qp.branches[i].ub[k]);
      outside(b.v[k], 0.0, l.v_max);
      outside(b.a[k], l.a_min, l.a_max);
      if (k <= qp.decision_step) {
        const BranchTrajectory& r = sol.branches[0];
        outside(b.s[k], r.s[k], r.s[k]);
        outside(b.v[k], r.v[k], r.v[k]);
        outside(b.a[k], r.a[k], r.a[k]);
        outside(b.j[k - 1], r.j[k - 1], r.j[k - 1]);
      }
    }
  }
  return worst;
}

[[maybe_unused]] double TrajectoryDistance(const QpSolution& x, const QpSolution& y) {
  double d = 0.0;
  for (size_t i = 0; i < x.branches.size(); ++i) {
    const BranchTrajectory& a = x.branches[i];
    const BranchTrajectory& b = y.branches[i];
    d = std::max({d, (a.s - b.s).cwiseAbs().maxCoeff(), (a.v - b.v).cwiseAbs().maxCoeff(),
                  (a.a - b.a).cwiseAbs().maxCoeff(), (a.j - b.j).cwiseAbs().maxCoeff()});
  }
  return d;
}

// Solves with both backends and checks the tree IPM against Ipopt; returns the verdict. In a
// build without Ipopt (-DDDPLAN_WITH_IPOPT=OFF) only the independent checks remain.
QpStatus ExpectAgreement(const MultiFutureQp& qp, const std::string& what) {
  TreeIpmQpSolver tree;
  const QpSolution fast = tree.Solve(qp);
  if (fast.status == QpStatus::kOptimal) {
    EXPECT_LE(IndependentViolation(qp, fast), kQpFeasibilityTol) << what;
    EXPECT_NEAR(fast.cost, TreeCost(qp, fast.branches), 1e-9 * (1 + std::abs(fast.cost)));
  }
#if DDPLAN_WITH_IPOPT
  IpoptQpSolver ipopt;
  const QpSolution ref = ipopt.Solve(qp);
  EXPECT_TRUE(ref.status == QpStatus::kOptimal || ref.status == QpStatus::kInfeasible)
      << what << ": ipopt " << ToString(ref.status);
  EXPECT_EQ(fast.status, ref.status)
      << what << ": tree_ipm " << ToString(fast.status) << " (" << fast.iterations
      << " iterations), ipopt " << ToString(ref.status);
  if (fast.status == QpStatus::kOptimal && ref.status == QpStatus::kOptimal) {
    EXPECT_NEAR(fast.cost, ref.cost, 1e-6 * std::max(1.0, std::abs(ref.cost))) << what;
    EXPECT_LE(TrajectoryDistance(fast, ref), 1e-4) << what;
  }
#endif
  return fast.status;
}

[[maybe_unused]] std::string Describe(int index, const MultiFutureQp& qp) {
  return "problem " + std::to_string(index) + " (m=" + std::to_string(qp.branches.size()) +
         " N=" + std::to_string(qp.horizon.steps) + " d=" + std::to_string(qp.decision_step) + ")";
}

TEST(TreeIpmQpSolver, IsTheDefaultBackend) {
  const std::vector<std::string> names = QpSolverNames();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), "tree_ipm");
#if DDPLAN_WITH_IPOPT
  EXPECT_NE(std::find(names.begin(), names.end(), "ipopt"), names.end());
#else
  EXPECT_EQ(std::find(names.begin(), names.end(), "ipopt"), names.end());
#endif
  EXPECT_EQ(MakeQpSolver("tree_ipm")->name(), "tree_ipm");
  EXPECT_EQ(TreeIpmQpSolver().name(), "tree_ipm");
}

#if DDPLAN_WITH_IPOPT
// Problems in the agreement test: Ipopt needs about 40 ms each, and under AddressSanitizer
// (whose allocator Ipopt's many allocations go through) about ten times that.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kDefaultAgreementProblems = 60;
#else
constexpr int kDefaultAgreementProblems = 500;
#endif

// The main property: on generated problems of every shape, feasible and infeasible, the
// tree IPM gives Ipopt's verdict, cost and trajectories. DDPLAN_QP_AGREEMENT_PROBLEMS
// overrides the count.
TEST(TreeIpmQpSolver, AgreesWithIpoptOnGeneratedProblems) {
  int count = kDefaultAgreementProblems;
  if (const char* env = std::getenv("DDPLAN_QP_AGREEMENT_PROBLEMS")) count = std::atoi(env);
  std::mt19937 rng(20240611);
  TreeIpmQpSolver tree;  // one solver for all: its workspace is reused across shapes
  IpoptQpSolver ipopt;
  int feasible = 0, infeasible = 0;
  for (int t = 0; t < count; ++t) {
    const MultiFutureQp qp = RandomProblem(rng);
    const std::string what = Describe(t, qp);
    const QpSolution fast = tree.Solve(qp);
    const QpSolution ref = ipopt.Solve(qp);
    ASSERT_TRUE(ref.status == QpStatus::kOptimal || ref.status == QpStatus::kInfeasible)
        << what << ": ipopt " << ToString(ref.status);
    ASSERT_EQ(fast.status, ref.status) << what << ": tree_ipm " << ToString(fast.status);
    if (ref.status == QpStatus::kInfeasible) {
      ++infeasible;
      continue;
    }
    ++feasible;
    EXPECT_LE(IndependentViolation(qp, fast), kQpFeasibilityTol) << what;
    EXPECT_NEAR(fast.cost, ref.cost, 1e-6 * std::max(1.0, std::abs(ref.cost))) << what;
    EXPECT_LE(TrajectoryDistance(fast, ref), 1e-4) << what;
  }
  // both verdicts must be well represented, or the property says little
  EXPECT_GE(feasible, count / 4);
  EXPECT_GE(infeasible, count / 4);
}
#endif  // DDPLAN_WITH_IPOPT

TEST(TreeIpmQpSolver, SingleStepHorizon) {
  for (int d : {0, 1}) {
    MultiFutureQp qp = FreeProblem(2, 1, d, 1.0, 0.5);
    qp.branches[1].ub[1] = 0.12;  // coasting reaches 0.1025 m
    EXPECT_EQ(ExpectAgreement(qp, "N=1 d=" + std::to_string(d)), QpStatus::kOptimal);
    qp.branches[1].ub[1] = 0.05;  // out of reach in one step
    EXPECT_EQ(ExpectAgreement(qp, "N=1 tight d=" + std::to_string(d)), QpStatus::kInfeasible);
  }
}

TEST(TreeIpmQpSolver, DecisionAtStartAndAtHorizon) {
  for (int d : {0, 40}) {
    MultiFutureQp qp = FreeProblem(3, 40, d, 2.0, 0.0);
    qp.branches[0].probability = 0.6;
    qp.branches[1].probability = 0.3;
    qp.branches[2].probability = 0.1;
    AddStop(qp.branches[1], 25, 6.0);
    for (int k = 30; k <= 40; ++k) qp.branches[2].lb[k] = 5.0;
    EXPECT_EQ(ExpectAgreement(qp, "d=" + std::to_string(d)), QpStatus::kOptimal);
  }
}

TEST(TreeIpmQpSolver, SingleBranchMatchesIpopt) {
  MultiFutureQp qp = FreeProblem(1, 60, 20, 0.5, 0.0);
  AddStop(qp.branches[0], 45, 7.0);
  EXPECT_EQ(ExpectAgreement(qp, "m=1"), QpStatus::kOptimal);
}

TEST(TreeIpmQpSolver, ZeroWidthCorridorIsMet) {
  MultiFutureQp qp = FreeProblem(2, 30, 10, 1.5, 0.0);
  qp.branches[0].lb[20] = qp.branches[0].ub[20] = 2.9;  // at exactly 2.9 m at t = 2 s
  qp.branches[1].lb[5] = qp.branches[1].ub[5] = 0.8;    // in the trunk: binds both
  // three zero-width steps in a row at 1.5 m/s
  for (int k = 25; k <= 27; ++k) qp.branches[1].lb[k] = qp.branches[1].ub[k] = 0.05 + 0.15 * k;
  TreeIpmQpSolver tree;
  const QpSolution sol = tree.Solve(qp);
  ASSERT_EQ(sol.status, QpStatus::kOptimal);
  EXPECT_NEAR(sol.branches[0].s[20], 2.9, 1e-7);
  EXPECT_NEAR(sol.branches[0].s[5], 0.8, 1e-7);
  EXPECT_NEAR(sol.branches[1].s[26], 3.95, 1e-7);
  EXPECT_EQ(ExpectAgreement(qp, "zero width"), QpStatus::kOptimal);
}

TEST(TreeIpmQpSolver, LongZeroWidthRuns) {
  // standing still between two touching obstacles for the whole horizon
  MultiFutureQp qp = FreeProblem(2, 40, 10, 0.0, 0.0);
  for (int k = 1; k <= 40; ++k) qp.branches[1].lb[k] = qp.branches[1].ub[k] = 0.0;
  EXPECT_EQ(ExpectAgreement(qp, "standing"), QpStatus::kOptimal);
  // the same while rolling at 1 m/s: the car cannot stop in zero distance
  qp.initial.v = 1.0;
  EXPECT_EQ(ExpectAgreement(qp, "rolling"), QpStatus::kInfeasible);
  // a run that starts later, once the car has stopped behind a stop line
  qp = FreeProblem(2, 50, 5, 1.0, 0.0);
  for (int k = 30; k <= 50; ++k) qp.branches[1].lb[k] = qp.branches[1].ub[k] = 1.5;
  EXPECT_EQ(ExpectAgreement(qp, "stop line"), QpStatus::kOptimal);
}

TEST(TreeIpmQpSolver, TouchingCorridorsOfTwoFutures) {
  // one future must be ahead of 1.5 m at step 10, the other behind it: only exactly 1.5
  // m serves both, so a trunk through step 10 has a zero-width corridor there
  MultiFutureQp qp = FreeProblem(2, 30, 12, 1.5, 0.0);
  for (int k = 10; k <= 30; ++k) qp.branches[0].lb[k] = 1.5;
  for (int k = 1; k <= 10; ++k) qp.branches[1].ub[k] = 1.5;
  EXPECT_EQ(ExpectAgreement(qp, "touching"), QpStatus::kOptimal);
  qp.branches[1].ub[10] = 1.5 - 1e-3;  // now they overlap nowhere
  EXPECT_EQ(ExpectAgreement(qp, "apart"), QpStatus::kInfeasible);
}

TEST(TreeIpmQpSolver, SpeedLimitIsActive) {
  MultiFutureQp qp = FreeProblem(1, 60, 0, 2.5, 0.0);
  qp.weights.v_ref = 5.0;  // wants more than v_max = 3
  TreeIpmQpSolver tree;
  const QpSolution sol = tree.Solve(qp);
  ASSERT_EQ(sol.status, QpStatus::kOptimal);
  EXPECT_LE(sol.branches[0].v.maxCoeff(), qp.limits.v_max + 1e-9);
  EXPECT_GT(sol.branches[0].v.maxCoeff(), qp.limits.v_max - 1e-4);
  EXPECT_EQ(ExpectAgreement(qp, "v_max"), QpStatus::kOptimal);
}

TEST(TreeIpmQpSolver, InitialStateOutsideTheLimits) {
  // slightly too fast: braking brings v under v_max by step 1
  MultiFutureQp qp = FreeProblem(2, 30, 5, 3.02, -1.0);
  EXPECT_EQ(ExpectAgreement(qp, "v0 a bit over"), QpStatus::kOptimal);
  qp.initial.v = 3.5;  // no jerk brings that down in one step
  EXPECT_EQ(ExpectAgreement(qp, "v0 far over"), QpStatus::kInfeasible);
  // braking harder than a_min: jerk 10 recovers 1 m/s² per step
  qp = FreeProblem(1, 30, 0, 2.0, -3.5);
  EXPECT_EQ(ExpectAgreement(qp, "a0 a bit under"), QpStatus::kOptimal);
  qp.initial.a = -4.5;
  EXPECT_EQ(ExpectAgreement(qp, "a0 far under"), QpStatus::kInfeasible);
}

TEST(TreeIpmQpSolver, InfeasibleCorridorsAreDetected) {
  MultiFutureQp qp = FreeProblem(1, 20, 0, 3.0, 0.0);
  AddStop(qp.branches[0], 1, 0.1);  // cannot stop within 0.1 m from 3 m/s
  EXPECT_EQ(ExpectAgreement(qp, "stop"), QpStatus::kInfeasible);
  qp = FreeProblem(2, 20, 8, 1.0, 0.0);
  qp.branches[0].lb[6] = 0.75;
  qp.branches[1].ub[6] = 0.5;  // the trunk cannot be both ahead and behind
  EXPECT_EQ(ExpectAgreement(qp, "inverted trunk"), QpStatus::kInfeasible);
}

TEST(TreeIpmQpSolver, DegenerateLimits) {
  // jerk pinned to zero: the car must coast, and coasting stays inside the corridor
  MultiFutureQp qp = FreeProblem(2, 20, 4, 1.0, 0.0);
  qp.limits.j_min = qp.limits.j_max = 0.0;
  AddStop(qp.branches[1], 15, 3.0);
  TreeIpmQpSolver tree;
  QpSolution sol = tree.Solve(qp);
  ASSERT_EQ(sol.status, QpStatus::kOptimal);
  EXPECT_NEAR(sol.branches[1].s[20], 2.0, 1e-6);
  AddStop(qp.branches[1], 15, 1.0);  // coasting passes 1 m at step 10
  EXPECT_EQ(tree.Solve(qp).status, QpStatus::kInfeasible);
  // standing still with v_max = 0
  qp = FreeProblem(1, 10, 0, 0.0, 0.0);
  qp.limits.v_max = 0.0;
  sol = tree.Solve(qp);
  ASSERT_EQ(sol.status, QpStatus::kOptimal);
  EXPECT_LE(sol.branches[0].v.cwiseAbs().maxCoeff(), 1e-6);
}

TEST(TreeIpmQpSolver, ReusedSolverMatchesFreshOnes) {
  // the workspace is kept between calls; the answer must not depend on what came before
  std::mt19937 rng(7);
  TreeIpmQpSolver reused;
  for (int t = 0; t < 40; ++t) {
    const MultiFutureQp qp = RandomProblem(rng, 30);
    const QpSolution a = reused.Solve(qp);
    const QpSolution b = TreeIpmQpSolver().Solve(qp);
    ASSERT_EQ(a.status, b.status) << t;
    EXPECT_EQ(a.iterations, b.iterations) << t;
    if (a.status == QpStatus::kOptimal) {
      EXPECT_EQ(a.cost, b.cost) << t;
    }
  }
}

// Convergence as the solver states it: every converged answer (optimal, or infeasible: the
// elastic optimum needs slack) stopped with the largest bound-row residual at most 1e-9 and
// the dual residual within dual_tolerance, or, on the loose path, within 1000 times it.
// Tighter dual tolerances than roundoff allows force the loose path; it must be taken, and
// stay within its factor.
TEST(TreeIpmQpSolver, ConvergedAnswersMeetTheStatedResiduals) {
  int optimal = 0, infeasible = 0, loose = 0;
  for (const double tol : {1e-8, 1e-10, 1e-11, 1e-12, 1e-13}) {
    TreeIpmOptions options;
    options.dual_tolerance = tol;
    TreeIpmQpSolver solver(options);
    std::mt19937 rng(11);
    for (int t = 0; t < 150; ++t) {
      const MultiFutureQp qp = RandomProblem(rng, 40);
      const QpSolution sol = solver.Solve(qp);
      if (sol.status == QpStatus::kIterationLimit) continue;
      ASSERT_NE(sol.status, QpStatus::kNumericalError) << t;
      ++(sol.status == QpStatus::kOptimal ? optimal : infeasible);
      EXPECT_LE(sol.primal_residual, 1e-9) << "tolerance " << tol << ", problem " << t;
      EXPECT_LE(sol.dual_residual, 1e3 * tol) << "tolerance " << tol << ", problem " << t;
      loose += sol.dual_residual > tol ? 1 : 0;
    }
  }
  EXPECT_GT(optimal, 300);
  EXPECT_GT(infeasible, 50);
  EXPECT_GT(loose, 0);  // the loose acceptance was exercised
}

TEST(TreeIpmQpSolver, RejectsMalformedProblems) {
  TreeIpmQpSolver solver;
  MultiFutureQp qp = FreeProblem(2, 10, 3);
  qp.decision_step = -1;
  EXPECT_THROW(solver.Solve(qp), std::invalid_argument);
  qp = FreeProblem(2, 10, 3);
  qp.branches[0].ub[4] = std::nan("");
  EXPECT_THROW(solver.Solve(qp), std::invalid_argument);
  qp = FreeProblem(2, 10, 3);
  qp.branches.clear();
  EXPECT_THROW(solver.Solve(qp), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::planner
