#include "twin/sweep/sweep.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tests/twin/crossing_scenario.h"
#include "tests/twin/mujoco_test_fixture.h"
#include "twin/io/model_paths.h"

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

// A run of the crossing scenario by planner p under truth `ped=crosses`, seed 1.
RunMetrics RunOf(const std::string& p, std::optional<double> t_goal) {
  RunMetrics m;
  m.scenario = "crossing";
  m.planner = p;
  m.truth = {{"ped", "crosses"}};
  m.seed = 1;
  m.reached_goal = t_goal.has_value();
  m.time_to_goal_s = t_goal;
  return m;
}

TEST(Sweep, StoppingSpeedAndBrakingChecks) {
  Scenario sc = Crossing();
  Expectation e;
  e.min_speed_at_least_mps = 1.0;
  e.stopped = false;
  e.max_brake_decel_at_most_mps2 = 2.0;
  e.max_brake_decel_at_least_mps2 = 0.5;
  sc.expectations = {e};
  RunMetrics m = RunOf("multi", 8.0);
  m.min_speed_mps = 1.2;
  m.max_brake_decel_mps2 = 1.0;
  EXPECT_TRUE(FailedExpectations(sc, m).empty());
  m.min_speed_mps = 0.04;  // came to rest (below kStoppedSpeedMps)
  m.max_brake_decel_mps2 = 2.9;
  const std::vector<std::string> failed = FailedExpectations(sc, m);
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_THAT(failed[0], HasSubstr("min_speed_mps 0.04 < 1"));
  EXPECT_THAT(failed[0], HasSubstr("stopped is true"));
  EXPECT_THAT(failed[0], HasSubstr("max_brake_decel_mps2 2.9 > 2"));
  m.max_brake_decel_mps2 = 0.1;
  EXPECT_THAT(FailedExpectations(sc, m)[0], HasSubstr("max_brake_decel_mps2 0.1 < 0.5"));
}

TEST(Sweep, TimeToGoalRelativeToAnotherPlannersRunOfTheSameTruthAndSeed) {
  Scenario sc = Crossing();
  Expectation e;
  e.planner = "multi";
  e.time_to_goal_vs = TimeToGoalVs{"conservative", 0.9};
  sc.expectations = {e};
  const RunMetrics multi = RunOf("multi", 9.0);
  RunMetrics other_seed = RunOf("conservative", 9.5);
  other_seed.seed = 2;
  RunMetrics other_truth = RunOf("conservative", 9.5);
  other_truth.truth = {{"ped", "walks_on"}};
  // only runs of another seed or truth: unchecked, not failed
  ExpectationReport r = CheckExpectations(sc, multi, {multi, other_seed, other_truth});
  EXPECT_TRUE(r.failed.empty());
  ASSERT_EQ(r.unchecked.size(), 1u);
  EXPECT_THAT(r.unchecked[0], HasSubstr("no conservative run"));
  // 9.0 > 0.9 x 9.5
  r = CheckExpectations(sc, multi, {multi, other_seed, RunOf("conservative", 9.5)});
  ASSERT_EQ(r.failed.size(), 1u);
  EXPECT_THAT(r.failed[0], HasSubstr("time_to_goal_s 9 > 0.9 x conservative's 9.5"));
  EXPECT_TRUE(r.unchecked.empty());
  // 9.0 <= 0.9 x 10.5; and the other planner never arriving is later than any time
  EXPECT_TRUE(CheckExpectations(sc, multi, {RunOf("conservative", 10.5)}).failed.empty());
  EXPECT_TRUE(CheckExpectations(sc, multi, {RunOf("conservative", std::nullopt)}).failed.empty());
  // not arriving at all fails
  EXPECT_EQ(CheckExpectations(sc, RunOf("multi", std::nullopt), {RunOf("conservative", 9.5)})
                .failed.size(),
            1u);
}

TEST(Sweep, AnyOfHoldsWhenOneOfItsChecksDoes) {
  Scenario sc = Crossing();
  Expectation e;
  e.planner = "most_likely";
  Expectation collides, brakes_hard;
  collides.collided = true;
  brakes_hard.max_brake_decel_at_least_mps2 = 2.5;
  e.any_of = {collides, brakes_hard};
  sc.expectations = {e};
  RunMetrics m = RunOf("most_likely", 9.0);
  m.max_brake_decel_mps2 = 1.0;
  const std::vector<std::string> failed = FailedExpectations(sc, m);
  ASSERT_EQ(failed.size(), 1u);
  EXPECT_THAT(failed[0], HasSubstr("none of any_of holds: collided is false, expected true; or "
                                   "max_brake_decel_mps2 1 < 2.5"));
  m.collided = true;
  EXPECT_TRUE(FailedExpectations(sc, m).empty());
  m.collided = false;
  m.max_brake_decel_mps2 = 2.8;
  EXPECT_TRUE(FailedExpectations(sc, m).empty());
}

// two files with one name would judge each other's relative expectations: refused, both named
TEST(Sweep, TwoScenariosWithOneNameAreRefusedNamingBothFiles) {
  Scenario a = Crossing();
  a.source = "a/one.yaml";
  Scenario b = Crossing();
  b.source = "b/two.yaml";
  Scenario c = Crossing();
  c.name = "other";
  EXPECT_NO_THROW(RequireDistinctNames({a, c}));
  try {
    RequireDistinctNames({a, c, b});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("b/two.yaml"));
    EXPECT_THAT(e.what(), HasSubstr("a/one.yaml"));
    EXPECT_THAT(e.what(), HasSubstr("'crossing'"));
  }
}

// the crossing scenario with these expectations
Scenario CrossingExpecting(std::vector<Expectation> expectations) {
  Scenario sc = Crossing();
  sc.expectations = std::move(expectations);
  return sc;
}

TEST(Sweep, RobustnessCasesAreTheRunsItsExpectationsNeed) {
  RunPerturbation late;
  late.latency_s = 0.1;
  RunPerturbation fast;
  fast.speed_scale = 1.3;
  Expectation multi_late;  // multi under latency, every truth; compared with conservative
  multi_late.planner = "multi";
  multi_late.perturbation = late;
  multi_late.time_to_goal_vs = TimeToGoalVs{"conservative", 1.0};
  Expectation crosses_fast;  // any planner, one truth, faster agents
  crosses_fast.truth = std::map<std::string, std::string>{{"ped", "crosses"}};
  crosses_fast.perturbation = fast;
  crosses_fast.at_fault_collided = false;
  Expectation again = multi_late;  // the same perturbation: no runs of its own
  again.time_to_goal_vs.reset();
  again.at_fault_collided = false;
  Expectation plain;
  plain.collided = false;
  const Scenario sc = CrossingExpecting({multi_late, crosses_fast, again, plain});
  const std::vector<SweepCase> cases = EnumerateRobustness({sc, Crossing()});
  // latency: 2 truths x (multi, conservative); speed: crosses x 3 planners
  ASSERT_EQ(cases.size(), 7u);
  const std::pair<const char*, planner::PlannerKind> want[] = {
      {"walks_on", planner::PlannerKind::kMulti},
      {"walks_on", planner::PlannerKind::kConservative},
      {"crosses", planner::PlannerKind::kMulti},
      {"crosses", planner::PlannerKind::kConservative},
      {"crosses", planner::PlannerKind::kMulti},
      {"crosses", planner::PlannerKind::kMostLikely},
      {"crosses", planner::PlannerKind::kConservative}};
  for (size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(cases[i].scenario.TruthMap().at("ped"), want[i].first) << i;
    EXPECT_EQ(cases[i].planner, want[i].second) << i;
    EXPECT_EQ(cases[i].perturbation, i < 4 ? late : fast) << i;
  }
  // the unperturbed sweep stays what it was
  EXPECT_EQ(EnumerateSweep({sc}).size(), 6u);
  for (const SweepCase& c : EnumerateSweep({sc})) EXPECT_FALSE(c.perturbation.Any());
}

TEST(Sweep, AnExpectationAppliesOnlyToRunsUnderItsPerturbation) {
  RunPerturbation late;
  late.latency_s = 0.1;
  Expectation robust;
  robust.planner = "multi";
  robust.perturbation = late;
  robust.at_fault_collided = false;
  robust.min_time_to_collision_s = 0.5;
  Expectation plain;
  plain.planner = "multi";
  plain.collided = false;
  const Scenario sc = CrossingExpecting({robust, plain});
  RunMetrics hit = RunOf("multi", 9.0);
  hit.collided = true;
  hit.at_fault_collided = true;
  hit.min_time_to_collision_s = 0.0;
  // unperturbed: only `plain` applies
  ExpectationReport r = CheckExpectations(sc, hit, {});
  ASSERT_EQ(r.failed.size(), 1u);
  EXPECT_THAT(r.failed[0], HasSubstr("collided is true, expected false"));
  // under the latency: only `robust`, both of its checks failing
  r = CheckExpectations(sc, hit, {}, late);
  ASSERT_EQ(r.failed.size(), 1u);
  EXPECT_THAT(r.failed[0], HasSubstr("at_fault_collided is true, expected false; "
                                     "min_time_to_collision_s 0 < 0.5"));
  // another perturbation: none applies
  RunPerturbation other = late;
  other.latency_s = 0.2;
  EXPECT_TRUE(CheckExpectations(sc, hit, {}, other).failed.empty());
  // rear-ended: collided, not at fault; no time-to-collision within the horizon holds
  RunMetrics rear_ended = hit;
  rear_ended.at_fault_collided = false;
  rear_ended.min_time_to_collision_s.reset();
  EXPECT_TRUE(CheckExpectations(sc, rear_ended, {}, late).failed.empty());
}

TEST(Sweep, APerturbationIsAppliedToTheRunsScenarioAndOptions) {
  Scenario sc = Crossing();
  EpisodeOptions opt;
  ApplyPerturbation({}, &sc, &opt);  // none: nothing changes
  EXPECT_EQ(sc.observation_noise.position, 0.0);
  EXPECT_TRUE(opt.truth_deviation.IsIdentity());
  EXPECT_EQ(opt.vesc.actuation_latency, EpisodeOptions{}.vesc.actuation_latency);
  RunPerturbation p;
  p.latency_s = 0.15;
  p.speed_scale = 0.7;
  p.shift_s = 0.5;
  p.noise_scale = 3.0;
  ApplyPerturbation(p, &sc, &opt);
  EXPECT_EQ(opt.vesc.actuation_latency, std::optional<double>(0.15));
  EXPECT_DOUBLE_EQ(opt.truth_deviation.speed_scale, 0.7);
  EXPECT_DOUBLE_EQ(opt.truth_deviation.time_shift_s, 0.5);
  // a noise-free scenario scales the reference noise
  EXPECT_DOUBLE_EQ(sc.observation_noise.position, 3.0 * kReferenceObservationNoise);
  EXPECT_DOUBLE_EQ(sc.observation_noise.heading, 3.0 * kReferenceObservationNoise);
  const ObservationNoise n = ScaleObservationNoise({0.01, 0.04}, 2.0);
  EXPECT_DOUBLE_EQ(n.position, 0.02);
  EXPECT_DOUBLE_EQ(n.heading, 0.08);
}

}  // namespace
}  // namespace ddp::twin
