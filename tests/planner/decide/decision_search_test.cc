#include "planner/decide/decision_search.h"

#include <gtest/gtest.h>

namespace ddp::planner {
namespace {

// A solver whose problem is feasible exactly for d ≤ d_star: checks the search itself.
class ThresholdSolver final : public QpSolver {
 public:
  explicit ThresholdSolver(int d_star) : d_star_(d_star) {}
  std::string name() const override { return "threshold"; }
  QpSolution Solve(const MultiFutureQp& qp) override {
    ++calls;
    QpSolution s;
    s.status = qp.decision_step <= d_star_ ? QpStatus::kOptimal : QpStatus::kInfeasible;
    s.cost = qp.decision_step;
    return s;
  }
  int calls = 0;

 private:
  int d_star_;
};

MultiFutureQp Qp() {
  MultiFutureQp qp;
  qp.horizon = {0.1, 50};
  return qp;
}

TEST(DecisionSearchTest, FindsTheLargestFeasibleStepExactly) {
  for (int d_star = 0; d_star <= 50; ++d_star) {
    ThresholdSolver solver(d_star);
    const DecisionResult r = SearchDecisionStep(solver, Qp(), 0, 30);
    ASSERT_TRUE(r.feasible);
    EXPECT_EQ(r.decision_step, std::min(d_star, 30)) << d_star;
    EXPECT_EQ(r.qp_solves, solver.calls);
    EXPECT_LE(r.qp_solves, 2 + 5);  // d_max, d_min, then ⌈log2 30⌉ bisections
    EXPECT_DOUBLE_EQ(r.solution.cost, r.decision_step);  // the solution belongs to that step
  }
}

TEST(DecisionSearchTest, OneSolveWhenTheRevealStepIsFeasible) {
  ThresholdSolver solver(40);
  const DecisionResult r = SearchDecisionStep(solver, Qp(), 0, 20);
  EXPECT_EQ(r.decision_step, 20);
  EXPECT_EQ(r.qp_solves, 1);
}

TEST(DecisionSearchTest, InfeasibleAtTheLowerEndMeansInfeasible) {
  ThresholdSolver none(-1);
  EXPECT_FALSE(SearchDecisionStep(none, Qp(), 0, 20).feasible);
  // a problem that cannot match the best delay so far costs two solves
  ThresholdSolver weak(5);
  const DecisionResult r = SearchDecisionStep(weak, Qp(), 10, 20);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.qp_solves, 2);
}

TEST(DecisionSearchTest, FixedModeSolvesAtExactlyThatStep) {
  ThresholdSolver solver(12);
  EXPECT_TRUE(FixedDecisionStep(solver, Qp(), 12).feasible);
  EXPECT_FALSE(FixedDecisionStep(solver, Qp(), 13).feasible);
  EXPECT_EQ(FixedDecisionStep(solver, Qp(), 99).decision_step, 50);
}

}  // namespace
}  // namespace ddp::planner
