#include "planner/stack/problem_assembly.h"

#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <stdexcept>
#include <vector>

namespace ddp::planner {
namespace {

const Path kEgoPath({{0.0, -0.3}, {20.0, -0.3}});
const Footprint kEgo{0.58, 0.31, 0.165};

AgentMotion Straight(double y0, double y1, double x, double speed) {
  return AgentMotion(Path({{x, y0}, {x, y1}}), SpeedProfile::Constant(speed));
}

// a pedestrian at x = 5 that waits on the kerb or crosses, and a car far off the road
std::vector<AgentBelief> Beliefs() {
  std::vector<AgentBelief> b;
  b.emplace_back("ped", std::vector<Hypothesis>{{"waits", 0.7, Straight(1.0, 1.0001, 5.0, 0.0)},
                                                {"crosses", 0.3, Straight(1.0, -3.0, 5.0, 1.0)}});
  b.emplace_back("car", std::vector<Hypothesis>{{"parked", 1.0, Straight(9.0, 9.0001, 8.0, 0.0)}});
  b[0].Update({0.0, 5.0, 1.0, 0.0});
  b[1].Update({0.0, 8.0, 9.0, 0.0});
  return b;
}

TEST(ProblemAssembly, ObstaclesPerAgentAndHypothesis) {
  const std::vector<AgentBelief> beliefs = Beliefs();
  const HypothesisObstacles obs = PredictObstacles(beliefs, {{0.3, 0.3, 0.0}, {0.58, 0.31, 0.0}},
                                                   {0.1, 0.1}, kEgoPath, kEgo, 0.0, {0.1, 50});
  ASSERT_EQ(obs.size(), 2u);
  ASSERT_EQ(obs[0].size(), 3u);  // two hypotheses and the catch-all
  ASSERT_EQ(obs[1].size(), 2u);
  EXPECT_TRUE(obs[0][0].empty());   // waiting on the kerb blocks nothing
  ASSERT_EQ(obs[0][1].size(), 1u);  // crossing blocks the path around x = 5 for a while
  EXPECT_EQ(obs[0][1][0].agent, "ped");
  EXPECT_TRUE(obs[0][2].empty());  // the catch-all is not in force
  EXPECT_TRUE(obs[1][0].empty());
}

TEST(ProblemAssembly, EachAgentKeepsItsOwnMargin) {
  const std::vector<AgentBelief> beliefs = Beliefs();
  const std::vector<Footprint> shapes = {{0.3, 0.3, 0.0}, {0.58, 0.31, 0.0}};
  const Horizon h{0.1, 50};
  const HypothesisObstacles narrow = PredictObstacles(beliefs, shapes, {0.05, 0.3}, kEgoPath, kEgo,
                                                      0.0, h);
  const HypothesisObstacles wide = PredictObstacles(beliefs, shapes, {0.25, 0.0}, kEgoPath, kEgo,
                                                    0.0, h);
  ASSERT_EQ(narrow[0][1].size(), 1u);
  ASSERT_EQ(wide[0][1].size(), 1u);
  // the crosser's margin, not the car's, sets its band: 0.2 m more on every side of it
  const StObstacle& n = narrow[0][1][0];
  const StObstacle& w = wide[0][1][0];
  const std::optional<SInterval> nb = n.BlockedAt(1.3), wb = w.BlockedAt(1.3);  // mid-crossing
  ASSERT_TRUE(nb && wb);
  EXPECT_NEAR(nb->lo - wb->lo, 0.2, 1e-6);
  EXPECT_NEAR(wb->hi - nb->hi, 0.2, 1e-6);
  EXPECT_LT(w.t_begin(), n.t_begin());
  EXPECT_GT(w.t_end(), n.t_end());
  EXPECT_THROW(PredictObstacles(beliefs, shapes, {0.1}, kEgoPath, kEgo, 0.0, h),
               std::invalid_argument);
}

TEST(ProblemAssembly, JointFuturesCarryTheirAgentsObstacles) {
  const std::vector<AgentBelief> beliefs = Beliefs();
  const HypothesisObstacles obs = PredictObstacles(beliefs, {{0.3, 0.3, 0.0}, {0.58, 0.31, 0.0}},
                                                   {0.1, 0.1}, kEgoPath, kEgo, 0.0, {0.1, 50});
  ProblemFrame frame;
  frame.ego = {1.0, 1.5, 0.0};
  frame.planner = PlannerKind::kConservative;
  const PlanningProblem p = AssembleProblem(frame, beliefs, obs, 0.0);
  EXPECT_EQ(p.planner, PlannerKind::kConservative);
  EXPECT_DOUBLE_EQ(p.ego.s, 1.0);
  EXPECT_EQ(p.decision.mode, DecisionConfig::Mode::kSearch);
  EXPECT_DOUBLE_EQ(p.decision.reveal_time, JointRevealTime(beliefs, 0.0, frame.horizon));
  ASSERT_EQ(p.futures.size(), 2u);
  EXPECT_EQ(p.futures[0].name, "ped=waits,car=parked");
  EXPECT_EQ(p.futures[1].name, "ped=crosses,car=parked");
  EXPECT_TRUE(p.futures[0].obstacles.empty());
  EXPECT_EQ(p.futures[1].obstacles.size(), 1u);
  EXPECT_NEAR(p.futures[0].probability + p.futures[1].probability, 1.0, 1e-15);
  EXPECT_NEAR(p.futures[0].probability, 0.7, 1e-9);
}

}  // namespace
}  // namespace ddp::planner
