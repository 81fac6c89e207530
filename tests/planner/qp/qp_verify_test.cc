#include "planner/qp/qp_verify.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "tests/planner/qp_test_problems.h"

// FinishVerified is what keeps a backend from passing a wrong answer as optimal: results that
// break a bound, the dynamics, the initial state or the trunk are built here directly, as a
// faulty backend would hand them over, and each must be refused.

namespace ddp::planner {
namespace {

using testing::FreeProblem;

constexpr int kSteps = 10;
constexpr int kDecision = 4;

// A branch that follows the dynamics exactly under the given jerks.
BranchTrajectory Follow(const MultiFutureQp& qp, const std::vector<double>& jerks) {
  BranchTrajectory b = BranchTrajectory::Starting(qp.initial, qp.horizon.steps);
  for (int k = 0; k < qp.horizon.steps; ++k) b.StepFrom(k, jerks[k], qp.horizon.dt);
  return b;
}

// Two branches sharing the trunk (jerk 0 up to the decision step), then one speeds up and
// one slows down: feasible for FreeProblem(2, kSteps, kDecision).
QpSolution Candidate(const MultiFutureQp& qp) {
  std::vector<double> up(kSteps, 0.0), down(kSteps, 0.0);
  for (int k = kDecision; k < kSteps; ++k) {
    up[k] = 1.0;
    down[k] = -1.0;
  }
  QpSolution sol;
  sol.branches = {Follow(qp, up), Follow(qp, down)};
  return sol;
}

QpStatus Verdict(const MultiFutureQp& qp, QpSolution sol) {
  FinishVerified(qp, QpStatus::kInfeasible, &sol);
  if (sol.status != QpStatus::kOptimal) {
    EXPECT_TRUE(sol.branches.empty());
  }
  return sol.status;
}

TEST(QpVerifyTest, AFeasibleResultBecomesOptimalWithItsTreeCost) {
  const MultiFutureQp qp = FreeProblem(2, kSteps, kDecision);
  QpSolution sol = Candidate(qp);
  EXPECT_EQ(MaxViolation(qp, sol.branches), 0.0);
  const double cost =
      0.5 * BranchCost(sol.branches[0], qp.weights) + 0.5 * BranchCost(sol.branches[1], qp.weights);
  FinishVerified(qp, QpStatus::kIterationLimit, &sol);
  EXPECT_EQ(sol.status, QpStatus::kOptimal);
  EXPECT_EQ(sol.branches.size(), 2u);
  EXPECT_DOUBLE_EQ(sol.cost, cost);
  EXPECT_DOUBLE_EQ(TreeCost(qp, sol.branches), cost);
}

TEST(QpVerifyTest, BranchCostIsTheObjectiveOfInterfacesSection2) {
  MultiFutureQp qp = FreeProblem(1, 2, 0);
  qp.weights = {2.0, 1.0, 3.0, 0.5, 0.25};
  const BranchTrajectory b = Follow(qp, {1.0, -2.0});
  double c = 0.0;
  for (int k = 1; k <= 2; ++k) c += std::pow(b.v[k] - 2.0, 2) + 3.0 * b.a[k] * b.a[k];
  c += 0.5 * (1.0 + 4.0) - 0.25 * b.s[2];
  EXPECT_NEAR(BranchCost(b, qp.weights), c, 1e-12);
}

TEST(QpVerifyTest, ABrokenBoundIsRefused) {
  MultiFutureQp qp = FreeProblem(2, kSteps, kDecision);
  const QpSolution sol = Candidate(qp);
  // the corridor ends 2e-6 short of where branch 1 is at step 7
  qp.branches[1].ub[7] = sol.branches[1].s[7] - 2e-6;
  EXPECT_NEAR(MaxViolation(qp, sol.branches), 2e-6, 1e-12);
  EXPECT_EQ(Verdict(qp, sol), QpStatus::kInfeasible);
  // within kQpFeasibilityTol it passes
  qp.branches[1].ub[7] = sol.branches[1].s[7] - 0.5e-6;
  EXPECT_EQ(Verdict(qp, sol), QpStatus::kOptimal);
  // a lower bound, and the limits on v, a, j
  qp = FreeProblem(2, kSteps, kDecision);
  qp.branches[0].lb[kSteps] = sol.branches[0].s[kSteps] + 1e-3;
  EXPECT_EQ(Verdict(qp, sol), QpStatus::kInfeasible);
  qp = FreeProblem(2, kSteps, kDecision);
  qp.limits.v_max = sol.branches[0].v[kSteps] - 1e-3;
  EXPECT_EQ(Verdict(qp, sol), QpStatus::kInfeasible);
  qp = FreeProblem(2, kSteps, kDecision);
  qp.limits.a_min = sol.branches[1].a[kSteps] + 1e-3;
  EXPECT_EQ(Verdict(qp, sol), QpStatus::kInfeasible);
  qp = FreeProblem(2, kSteps, kDecision);
  qp.limits.j_max = 0.5;
  EXPECT_EQ(Verdict(qp, sol), QpStatus::kInfeasible);
}

TEST(QpVerifyTest, BrokenDynamicsAreRefused) {
  const MultiFutureQp qp = FreeProblem(2, kSteps, kDecision);
  const QpSolution good = Candidate(qp);
  // each state of a step off by 1e-5 from where the jerk takes it
  for (Eigen::VectorXd BranchTrajectory::*x :
       {&BranchTrajectory::s, &BranchTrajectory::v, &BranchTrajectory::a}) {
    QpSolution sol = good;
    (sol.branches[1].*x)[6] += 1e-5;
    EXPECT_EQ(Verdict(qp, sol), QpStatus::kInfeasible);
  }
  // a jerk that is not the one the states followed
  QpSolution sol = good;
  sol.branches[0].j[8] += 1e-3;
  EXPECT_EQ(Verdict(qp, sol), QpStatus::kInfeasible);
  // a start away from the initial state (the rest consistent with it)
  MultiFutureQp moved = qp;
  moved.initial.v += 1e-3;
  EXPECT_EQ(Verdict(moved, good), QpStatus::kInfeasible);
}

TEST(QpVerifyTest, BranchesThatSplitBeforeTheDecisionStepAreRefused) {
  MultiFutureQp qp = FreeProblem(2, kSteps, kDecision);
  const QpSolution sol = Candidate(qp);
  EXPECT_EQ(Verdict(qp, sol), QpStatus::kOptimal);
  qp.decision_step = kDecision + 1;  // the branches' jerks differ at step kDecision
  EXPECT_GT(MaxViolation(qp, sol.branches), 1.0);
  EXPECT_EQ(Verdict(qp, sol), QpStatus::kInfeasible);
}

TEST(QpVerifyTest, AResultOfTheWrongShapeIsRefused) {
  const MultiFutureQp qp = FreeProblem(2, kSteps, kDecision);
  QpSolution sol = Candidate(qp);
  sol.branches.pop_back();
  EXPECT_TRUE(std::isinf(MaxViolation(qp, sol.branches)));
  EXPECT_EQ(Verdict(qp, sol), QpStatus::kInfeasible);
  sol = Candidate(qp);
  sol.branches[0].j.conservativeResize(kSteps - 1);
  EXPECT_EQ(Verdict(qp, sol), QpStatus::kInfeasible);
  sol = Candidate(qp);
  sol.branches[1].s[3] = std::nan("");
  EXPECT_EQ(Verdict(qp, sol), QpStatus::kInfeasible);
  // what a violation is called is the backend's
  sol = Candidate(qp);
  sol.branches.clear();
  FinishVerified(qp, QpStatus::kNumericalError, &sol);
  EXPECT_EQ(sol.status, QpStatus::kNumericalError);
}

}  // namespace
}  // namespace ddp::planner
