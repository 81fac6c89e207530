// Solving relative to the ego (issue #12): the frame shifts the problem and back exactly, and
// the planner's answer does not depend on where the car is, for both QP backends.

#include "planner/decide/ego_frame.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "planner/decide/speed_planner.h"
#include "planner/io/problem_json.h"
#include "tests/test_paths.h"

namespace ddp::planner {
namespace {

PlanningProblem Shifted(PlanningProblem p, double by) {
  p.ego.s += by;
  for (Future& f : p.futures) {
    for (StObstacle& o : f.obstacles) {
      for (BandSample& b : o.samples) {
        b.s_lo += by;
        b.s_hi += by;
      }
    }
  }
  return p;
}

PlanningProblem Pedestrian8020() {
  std::ifstream in(ddp::test::SourceDir() / "models/problems/pedestrian_80_20.json");
  std::stringstream text;
  text << in.rdbuf();
  return ParseProblem(text.str());
}

TEST(EgoFrameTest, PutsTheEgoAtZeroAndShiftsBack) {
  const PlanningProblem p = Shifted(Pedestrian8020(), 1234.5);
  const EgoFrame frame(p);
  EXPECT_EQ(frame.offset(), 1234.5);
  EXPECT_EQ(frame.problem().ego.s, 0.0);
  EXPECT_EQ(frame.problem().ego.v, p.ego.v);
  const BandSample& b = frame.problem().futures[1].obstacles[0].samples[0];
  EXPECT_EQ(b.s_lo, 4.0);
  EXPECT_EQ(b.s_hi, 6.0);
  EXPECT_EQ(b.t, 1.5);
  BranchTrajectory t = BranchTrajectory::Starting(frame.problem().ego, 3);
  t.s << 0.0, 0.5, 1.0, 1.5;
  frame.ToPath(&t);
  EXPECT_EQ(t.s[0], p.ego.s);  // exactly the measured state
  EXPECT_EQ(t.s[3], 1236.0);
}

TEST(EgoFrameTest, AnEgoAtZeroIsNotCopied) {
  const PlanningProblem p = Pedestrian8020();
  const EgoFrame frame(p);
  EXPECT_EQ(&frame.problem(), &p);
}

// Random problems in the spirit of speed_planner_test's property test, built directly.
PlanningProblem RandomProblem(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PlanningProblem p;
  p.horizon = {0.1, 20 + static_cast<int>(u(rng) * 30)};
  p.ego = {0.0, 3.0 * u(rng), -1.0 + 2.0 * u(rng)};
  const int m = 1 + static_cast<int>(u(rng) * 3);
  double rest = 1.0;
  for (int i = 0; i < m; ++i) {
    Future f;
    f.name = "f" + std::to_string(i);
    f.probability = i == m - 1 ? rest : rest * (0.2 + 0.6 * u(rng));
    rest -= f.probability;
    const int k = static_cast<int>(u(rng) * 3);
    for (int o = 0; o < k; ++o) {
      const double t0 = u(rng) * 4, s0 = 1 + u(rng) * 10;
      f.obstacles.push_back(StObstacle::Rectangle(
          "a" + std::to_string(o), t0, t0 + 0.3 + u(rng) * 2, s0, s0 + 0.3 + u(rng) * 2));
    }
    p.futures.push_back(std::move(f));
  }
  p.decision.mode = DecisionConfig::Mode::kSearch;
  p.decision.reveal_time = u(rng) * 3;
  return p;
}

// Same status and decision step, cost moved by exactly −w_s·shift (to tolerance), and every
// branch's s moved by the shift.
void ExpectShiftInvariant(const std::string& solver, int cases, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int ok = 0;
  for (int c = 0; c < cases; ++c) {
    const PlanningProblem p = RandomProblem(rng);
    const double shift = 1e6 * u(rng);
    PlannerOptions options;
    options.solver = solver;
    SpeedPlanner at_zero(options), far(options);
    const Plan a = at_zero.MakePlan(p);
    const Plan b = far.MakePlan(Shifted(p, shift));
    ASSERT_EQ(a.status, b.status) << solver << " case " << c << " shift " << shift;
    EXPECT_EQ(a.decision_step, b.decision_step) << solver << " case " << c;
    const double expected = a.cost - p.weights.w_s * shift;
    EXPECT_NEAR(b.cost, expected, 1e-6 * std::max(1.0, std::abs(a.cost)) + 1e-9 * std::abs(shift))
        << solver << " case " << c;
    ASSERT_EQ(a.branches.size(), b.branches.size());
    for (size_t i = 0; i < a.branches.size(); ++i) {
      const Eigen::VectorXd d = b.branches[i].trajectory.s.array() - shift;
      EXPECT_LT((d - a.branches[i].trajectory.s).cwiseAbs().maxCoeff(), 1e-5) << solver << " " << c;
    }
    ok += a.status == PlanStatus::kOk ? 1 : 0;
  }
  EXPECT_GT(ok, cases / 2);  // the generator must mostly make solvable problems
}

TEST(EgoFrameTest, TreeIpmPlansDoNotDependOnWhereTheCarIs) {
  ExpectShiftInvariant("tree_ipm", 60, 12);
}

TEST(EgoFrameTest, ShiftedPedestrianPlansLikeTheOriginal) {
  // issue #12 with the default backend: same plan wherever the car is
  SpeedPlanner planner;
  const Plan plan = planner.MakePlan(Shifted(Pedestrian8020(), 1e8));
  EXPECT_EQ(plan.status, PlanStatus::kOk);
  EXPECT_EQ(plan.decision_step, 10);
  EXPECT_EQ(plan.branches[0].trajectory.s[0], 1e8);
}

// The fallbacks shift the previous plan, which is on the path: they must not be moved twice,
// and their check against the current obstacles happens in the ego frame. As in
// SpeedPlannerTest.FallbackShiftsThePreviousPlanWhileItStillAvoidsTheObstacles, the measured
// state jumps into an obstacle (no basin holds s_0) that the previous plan stays clear of.
TEST(EgoFrameTest, FallbacksAndEmergencyStopsStayOnThePath) {
  constexpr double kFar = 1e6;
  SpeedPlanner planner;
  PlanningProblem p = Shifted(Pedestrian8020(), kFar);
  const Plan first = planner.MakePlan(p);
  ASSERT_EQ(first.status, PlanStatus::kOk);
  p.ego.s = kFar + 8.0;
  p.futures[0].obstacles = {StObstacle::Rectangle("a", 0.0, 0.3, kFar + 7.9, kFar + 8.1)};
  const Plan second = planner.MakePlan(p);
  ASSERT_EQ(second.status, PlanStatus::kFallback);
  EXPECT_EQ(second.branches[0].trajectory.s[0], first.branches[0].trajectory.s[1]);
  EXPECT_EQ(second.branches[0].decisions[0], Side::kAfter);
  SpeedPlanner fresh;
  const Plan stop = fresh.MakePlan(p);
  ASSERT_EQ(stop.status, PlanStatus::kEmergency);
  EXPECT_EQ(stop.branches[0].trajectory.s[0], kFar + 8.0);
  EXPECT_GT(stop.branches[0].trajectory.s[p.horizon.steps], kFar + 8.0);
}

#if DDPLAN_WITH_IPOPT
TEST(EgoFrameTest, IpoptPlansDoNotDependOnWhereTheCarIs) { ExpectShiftInvariant("ipopt", 8, 13); }

// Issue #12: shifted 1e8 m, Ipopt planned `emergency` after 250 ms; unshifted `ok`, d = 10.
TEST(EgoFrameTest, IpoptPlansThePedestrianShifted1e8LikeTheOriginal) {
  PlannerOptions options;
  options.solver = "ipopt";
  SpeedPlanner planner(options);
  const Plan plan = planner.MakePlan(Shifted(Pedestrian8020(), 1e8));
  EXPECT_EQ(plan.status, PlanStatus::kOk);
  EXPECT_EQ(plan.decision_step, 10);
}
#endif

}  // namespace
}  // namespace ddp::planner
