#include "twin/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "crossing_scenario.h"
#include "mujoco_test_fixture.h"
#include "twin/model_paths.h"

namespace ddp::twin {
namespace {

using ::testing::HasSubstr;

Scenario Crossing() {
  return ParseScenario(testing::CrossingScenarioYaml("crossing", "4.0", "crosses"), "crossing.yaml",
                       ModelsDir());
}

TEST(Sweep, EveryTruthTimesEveryPlannerInAStableOrder) {
  Scenario two = Crossing();
  two.agents.push_back(two.agents[0]);
  two.agents[1].name = "ped2";
  const std::vector<SweepCase> cases = EnumerateSweep({Crossing(), two});
  // 2 truths x 3 planners, then 2 x 2 truths x 3 planners
  ASSERT_EQ(cases.size(), 6u + 12u);
  EXPECT_EQ(cases[0].scenario.agents[0].truth, 0);
  EXPECT_EQ(cases[0].planner, planner::PlannerKind::kMulti);
  EXPECT_EQ(cases[1].planner, planner::PlannerKind::kMostLikely);
  EXPECT_EQ(cases[2].planner, planner::PlannerKind::kConservative);
  EXPECT_EQ(cases[3].scenario.agents[0].truth, 1);
  // the last agent varies fastest
  EXPECT_EQ(cases[6].scenario.TruthMap(),
            (std::map<std::string, std::string>{{"ped", "walks_on"}, {"ped2", "walks_on"}}));
  EXPECT_EQ(cases[9].scenario.TruthMap(),
            (std::map<std::string, std::string>{{"ped", "walks_on"}, {"ped2", "crosses"}}));
  std::set<std::string> distinct;
  for (const SweepCase& c : cases) {
    std::string key = c.scenario.agents.size() == 2 ? "two:" : "one:";
    for (const auto& [a, f] : c.scenario.TruthMap()) key += a + "=" + f + ",";
    distinct.insert(key + planner::ToString(c.planner));
  }
  EXPECT_EQ(distinct.size(), cases.size());
}

TEST(Sweep, ShardsPartitionTheCases) {
  const std::vector<SweepCase> cases = EnumerateSweep({Crossing()});
  size_t total = 0;
  for (int s = 0; s < 4; ++s) {
    const std::vector<SweepCase> part = Shard(cases, s, 4);
    total += part.size();
    for (size_t i = 0; i < part.size(); ++i) {
      EXPECT_EQ(part[i].planner, cases[s + 4 * i].planner);
    }
  }
  EXPECT_EQ(total, cases.size());
}

TEST(Sweep, ExpectationsApplyByPlannerAndTruth) {
  Scenario sc = Crossing();
  Expectation safe;
  safe.planner = "multi";
  safe.collided = false;
  safe.min_clearance_m = 0.05;
  Expectation arrives;
  arrives.truth = std::map<std::string, std::string>{{"ped", "walks_on"}};
  arrives.max_time_to_goal_s = 6.0;
  sc.expectations = {safe, arrives};

  RunMetrics m;
  m.planner = "multi";
  m.truth = {{"ped", "crosses"}};
  m.collided = true;
  m.min_clearance_m = 0.0;
  const std::vector<std::string> failed = FailedExpectations(sc, m);
  ASSERT_EQ(failed.size(), 1u);  // "arrives" is for the other truth
  EXPECT_THAT(failed[0], HasSubstr("collided is true, expected false"));
  EXPECT_THAT(failed[0], HasSubstr("min_clearance_m 0 < 0.05"));

  m.planner = "most_likely";  // "safe" is for multi only
  EXPECT_TRUE(FailedExpectations(sc, m).empty());
  m.truth = {{"ped", "walks_on"}};
  ASSERT_EQ(FailedExpectations(sc, m).size(), 1u);
  EXPECT_THAT(FailedExpectations(sc, m)[0], HasSubstr("time_to_goal_s none > 6"));
  m.time_to_goal_s = 5.5;
  EXPECT_TRUE(FailedExpectations(sc, m).empty());
}

}  // namespace
}  // namespace ddp::twin
