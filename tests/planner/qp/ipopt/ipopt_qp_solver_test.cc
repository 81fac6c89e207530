#include "planner/qp/ipopt/ipopt_qp_solver.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "planner/qp/qp_registry.h"
#include "planner/qp/qp_verify.h"
#include "tests/planner/qp_test_problems.h"

namespace ddp::planner {
namespace {

using testing::AddStop;
using testing::FreeProblem;
using testing::kInf;

// Minimizes the single-branch cost without inequality constraints by hand: the states are
// linear in the jerks (x = x_free + F j), so the cost is a quadratic in j solved densely.
BranchTrajectory UnconstrainedOptimum(const MultiFutureQp& qp) {
  const int n = qp.horizon.steps;
  const double dt = qp.horizon.dt;
  const Weights& w = qp.weights;
  Eigen::Matrix3d a;
  a << 1, dt, dt * dt / 2, 0, 1, dt, 0, 0, 1;
  const Eigen::Vector3d bj(dt * dt * dt / 6, dt * dt / 2, dt);
  // state k = a^k x0 + Σ_{i<k} a^{k-1-i} bj j_i
  std::vector<Eigen::Vector3d> free(n + 1);
  std::vector<Eigen::MatrixXd> sens(n + 1, Eigen::MatrixXd::Zero(3, n));
  free[0] = Eigen::Vector3d(qp.initial.s, qp.initial.v, qp.initial.a);
  for (int k = 0; k < n; ++k) {
    free[k + 1] = a * free[k];
    sens[k + 1] = a * sens[k];
    sens[k + 1].col(k) += bj;
  }
  Eigen::MatrixXd h = 2 * w.w_j * Eigen::MatrixXd::Identity(n, n);
  Eigen::VectorXd g = Eigen::VectorXd::Zero(n);
  for (int k = 1; k <= n; ++k) {
    const Eigen::RowVectorXd fv = sens[k].row(1), fa = sens[k].row(2);
    h += 2 * w.w_v * fv.transpose() * fv + 2 * w.w_a * fa.transpose() * fa;
    g += 2 * w.w_v * (free[k](1) - w.v_ref) * fv.transpose() +
         2 * w.w_a * free[k](2) * fa.transpose();
  }
  g -= w.w_s * sens[n].row(0).transpose();
  const Eigen::VectorXd j = h.ldlt().solve(-g);
  BranchTrajectory b;
  b.s.resize(n + 1);
  b.v.resize(n + 1);
  b.a.resize(n + 1);
  b.j = j;
  for (int k = 0; k <= n; ++k) {
    const Eigen::Vector3d x = free[k] + sens[k] * j;
    b.s[k] = x(0);
    b.v[k] = x(1);
    b.a[k] = x(2);
  }
  return b;
}

TEST(IpoptQpSolver, NameAndFactory) {
  IpoptQpSolver solver;
  EXPECT_EQ(solver.name(), "ipopt");
  EXPECT_EQ(MakeQpSolver("ipopt")->name(), "ipopt");
  try {
    MakeQpSolver("no_such_solver");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ipopt"), std::string::npos) << e.what();
  }
}

TEST(IpoptQpSolver, CoastingAtReferenceSpeedCostsNothing) {
  // at v_ref with zero accel and no progress reward the optimum is j ≡ 0 and cost 0
  MultiFutureQp qp = FreeProblem(1, 30, 0, 2.0, 0.0);
  qp.weights.v_ref = 2.0;
  qp.weights.w_s = 0.0;
  IpoptQpSolver solver;
  const QpSolution sol = solver.Solve(qp);
  ASSERT_EQ(sol.status, QpStatus::kOptimal);
  EXPECT_NEAR(sol.cost, 0.0, 1e-8);
  for (int k = 0; k < 30; ++k) EXPECT_NEAR(sol.branches[0].j[k], 0.0, 1e-5);
  for (int k = 0; k <= 30; ++k) EXPECT_NEAR(sol.branches[0].s[k], 2.0 * 0.1 * k, 1e-6);
}

TEST(IpoptQpSolver, FreeRoadAcceleratesSmoothlyToReference) {
  MultiFutureQp qp = FreeProblem(1, 80, 0, 0.5, 0.0);
  qp.weights.v_ref = 2.0;
  IpoptQpSolver solver;
  const QpSolution sol = solver.Solve(qp);
  ASSERT_EQ(sol.status, QpStatus::kOptimal);
  const BranchTrajectory& b = sol.branches[0];
  EXPECT_LE(MaxViolation(qp, sol.branches), kQpFeasibilityTol);
  EXPECT_NEAR(b.v[80], 2.0, 0.05);
  for (int k = 1; k <= 80; ++k) EXPECT_GE(b.v[k], b.v[k - 1] - 1e-6) << "k=" << k;
  // the bounds are inactive, so the answer is the unconstrained optimum computed by hand
  const BranchTrajectory ref = UnconstrainedOptimum(qp);
  EXPECT_NEAR(sol.cost, BranchCost(ref, qp.weights), 1e-7 * std::abs(sol.cost));
  for (int k = 0; k <= 80; ++k) EXPECT_NEAR(b.v[k], ref.v[k], 1e-5);
}

TEST(IpoptQpSolver, TwoBranchesShareTheTrunkThenDiffer) {
  const int n = 50, d = 10;
  MultiFutureQp qp = FreeProblem(2, n, d, 2.0, 0.0);
  qp.branches[0].probability = 0.7;
  qp.branches[1].probability = 0.3;
  AddStop(qp.branches[1], 30, 6.0);  // this future blocks the road at 6 m from t = 3 s
  IpoptQpSolver solver;
  const QpSolution sol = solver.Solve(qp);
  ASSERT_EQ(sol.status, QpStatus::kOptimal);
  ASSERT_EQ(sol.branches.size(), 2u);
  EXPECT_LE(MaxViolation(qp, sol.branches), kQpFeasibilityTol);
  const BranchTrajectory& b0 = sol.branches[0];
  const BranchTrajectory& b1 = sol.branches[1];
  for (int k = 0; k <= d; ++k) {
    EXPECT_NEAR(b0.s[k], b1.s[k], 1e-9);
    EXPECT_NEAR(b0.v[k], b1.v[k], 1e-9);
    EXPECT_NEAR(b0.a[k], b1.a[k], 1e-9);
    if (k < d) {
      EXPECT_NEAR(b0.j[k], b1.j[k], 1e-9);
    }
  }
  EXPECT_LE(b1.s[n], 6.0 + 1e-9);
  EXPECT_GT(b0.s[n], b1.s[n] + 3.0);  // the free branch keeps going
  EXPECT_GT(std::abs(b0.j[d] - b1.j[d]), 1e-3);
  EXPECT_NEAR(sol.cost, TreeCost(qp, sol.branches), 1e-12);
}

TEST(IpoptQpSolver, ImpossibleDecelerationIsInfeasible) {
  // at 3 m/s the car covers about 0.3 m in the first step whatever the jerk
  MultiFutureQp qp = FreeProblem(1, 20, 0, 3.0, 0.0);
  AddStop(qp.branches[0], 1, 0.1);
  IpoptQpSolver solver;
  EXPECT_EQ(solver.Solve(qp).status, QpStatus::kInfeasible);
}

TEST(IpoptQpSolver, InvertedCorridorIsInfeasible) {
  MultiFutureQp qp = FreeProblem(2, 20, 5, 1.0, 0.0);
  // coasting reaches 0.3 m at step 3, and jerk moves that by a few cm either way
  qp.branches[0].lb[3] = 0.31;
  qp.branches[1].ub[3] = 0.29;  // only the shared trunk meets both, and it cannot
  IpoptQpSolver solver;
  EXPECT_EQ(solver.Solve(qp).status, QpStatus::kInfeasible);
  qp.decision_step = 0;  // split at once, each branch has three jerks to make its side
  EXPECT_EQ(solver.Solve(qp).status, QpStatus::kOptimal);
}

TEST(IpoptQpSolver, CostIsTreeCostOfTheTrajectories) {
  MultiFutureQp qp = FreeProblem(3, 40, 8, 1.5, 0.5);
  qp.branches[0].probability = 0.5;
  qp.branches[1].probability = 0.3;
  qp.branches[2].probability = 0.2;
  AddStop(qp.branches[1], 20, 5.0);
  for (int k = 25; k <= 40; ++k) qp.branches[2].lb[k] = 4.5;  // must pass 4.5 m by t = 2.5 s
  IpoptQpSolver solver;
  const QpSolution sol = solver.Solve(qp);
  ASSERT_EQ(sol.status, QpStatus::kOptimal);
  EXPECT_NEAR(sol.cost, TreeCost(qp, sol.branches), 1e-12);
  EXPECT_LE(MaxViolation(qp, sol.branches), kQpFeasibilityTol);
  EXPECT_GE(sol.branches[2].s[25], 4.5 - 1e-9);
  EXPECT_GT(sol.iterations, 0);
}

TEST(IpoptQpSolver, IgnoresIpoptOptFile) {
  // an options file in the working directory must not change the answer
  MultiFutureQp qp = FreeProblem(1, 20, 0, 1.0, 0.0);
  IpoptQpSolver clean;
  const double cost = clean.Solve(qp).cost;
  {
    std::FILE* f = std::fopen("ipopt.opt", "w");
    ASSERT_NE(f, nullptr);
    std::fputs("max_iter 1\n", f);
    std::fclose(f);
  }
  IpoptQpSolver solver;
  const QpSolution sol = solver.Solve(qp);
  std::remove("ipopt.opt");
  ASSERT_EQ(sol.status, QpStatus::kOptimal);
  EXPECT_NEAR(sol.cost, cost, 1e-12);
}

TEST(IpoptQpSolver, RejectsMalformedProblems) {
  IpoptQpSolver solver;
  MultiFutureQp qp = FreeProblem(2, 10, 3);
  qp.decision_step = 11;
  EXPECT_THROW(solver.Solve(qp), std::invalid_argument);
  qp = FreeProblem(2, 10, 3);
  qp.branches[1].lb.resize(5);
  EXPECT_THROW(solver.Solve(qp), std::invalid_argument);
  qp = FreeProblem(2, 10, 3);
  qp.branches[0].probability = 0.9;
  EXPECT_THROW(solver.Solve(qp), std::invalid_argument);
  qp = FreeProblem(1, 10, 3);
  qp.initial.v = kInf;
  EXPECT_THROW(solver.Solve(qp), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::planner
