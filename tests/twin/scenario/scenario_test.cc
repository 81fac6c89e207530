#include "twin/scenario/scenario.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "tests/twin/mujoco_test_fixture.h"
#include "twin/world/world.h"
#include "twin/io/yaml_fields.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;
using ::testing::AllOf;
using ::testing::HasSubstr;

const char* const kBase = R"(name: test_scenario
description: for the tests
scene: street
duration: 10.0
ego:
  path: [[-8.0, -0.3], [12.0, -0.3]]
  speed: 1.5
  goal: 18.0
  limits: {v_max: 2.5, a_min: -3.0}
  weights: {v_ref: 2.0}
agents:
  - name: ped
    type: pedestrian
    size: [0.3, 0.4]
    futures:
      - name: walks_on
        probability: 0.8
        path: [[0.0, 1.2], [6.0, 1.2], [12.0, 1.2]]
        speed: 0.7
      - name: crosses
        probability: 0.2
        path: [[0.0, 1.2], [4.5, 1.2], [5.0, 0.7], [5.0, -2.0]]
        speed: [[0.0, 0.7], [2.0, 1.0]]
    truth: crosses
)";

// kBase with one substring replaced (it must occur)
std::string With(const std::string& from, const std::string& to) {
  std::string s = kBase;
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the base scenario";
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

Scenario Parse(const std::string& text) { return ParseScenario(text, "bad.yaml", ModelsDir()); }

// the InputError message for text ("" if it parses)
std::string ErrorOf(const std::string& text) {
  try {
    Parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioTest, ParsesTheInterfaceExample) {
  const Scenario s = Parse(kBase);
  EXPECT_EQ(s.name, "test_scenario");
  EXPECT_EQ(s.scene, "street");
  EXPECT_EQ(s.scene_file, ModelsDir() / "scenes" / "street.xml");
  EXPECT_DOUBLE_EQ(s.duration, 10.0);
  EXPECT_DOUBLE_EQ(s.ego.path.length(), 20.0);
  EXPECT_DOUBLE_EQ(s.ego.speed, 1.5);
  EXPECT_DOUBLE_EQ(s.ego.goal, 18.0);
  EXPECT_DOUBLE_EQ(s.ego.limits.v_max, 2.5);
  EXPECT_DOUBLE_EQ(s.ego.limits.a_max, planner::Limits{}.a_max);  // default kept
  EXPECT_DOUBLE_EQ(s.ego.weights.v_ref, 2.0);
  EXPECT_DOUBLE_EQ(s.ego.weights.w_j, planner::Weights{}.w_j);
  ASSERT_EQ(s.agents.size(), 1u);
  const ScenarioAgent& a = s.agents[0];
  EXPECT_EQ(a.kind, AgentKind::kPedestrian);
  EXPECT_DOUBLE_EQ(a.length, 0.3);
  EXPECT_DOUBLE_EQ(a.width, 0.4);
  ASSERT_EQ(a.futures.size(), 2u);
  EXPECT_EQ(a.Truth().name, "crosses");
  EXPECT_DOUBLE_EQ(a.futures[1].speed.SpeedAt(1.0), 0.85);
  EXPECT_EQ(s.TruthMap().at("ped"), "crosses");
  EXPECT_EQ(s.Bodies()[0].width, 0.4);
  EXPECT_DOUBLE_EQ(s.observation_noise.position, 0.0);
  EXPECT_FALSE(s.seed.has_value());
  EXPECT_TRUE(s.expectations.empty());
}

TEST(ScenarioTest, YamlThatDoesNotParseNamesFileAndLine) {
  EXPECT_THAT(ErrorOf("name: [unclosed\nscene: street\n"),
              AllOf(HasSubstr("bad.yaml"), HasSubstr("line"), HasSubstr("does not parse")));
}

TEST(ScenarioTest, MissingFieldsAreNamed) {
  EXPECT_THAT(ErrorOf(With("duration: 10.0\n", "")),
              AllOf(HasSubstr("bad.yaml: duration: missing")));
  EXPECT_THAT(ErrorOf(With("  goal: 18.0\n", "")), HasSubstr("bad.yaml: ego.goal: missing"));
  EXPECT_THAT(ErrorOf(With("        speed: 0.7\n", "")),
              HasSubstr("bad.yaml: agents[0].futures[0].speed: missing"));
  EXPECT_THAT(ErrorOf(With("    truth: crosses\n", "")),
              HasSubstr("bad.yaml: agents[0].truth: missing"));
  EXPECT_THAT(ErrorOf(With("        probability: 0.8\n", "")),
              HasSubstr("agents[0].futures[0].probability: missing"));
}

TEST(ScenarioTest, MistypedFieldsAreNamed) {
  EXPECT_THAT(ErrorOf(With("duration: 10.0", "duration: long")),
              HasSubstr("bad.yaml: duration: expected a finite number, got 'long'"));
  EXPECT_THAT(ErrorOf(With("duration: 10.0", "duration: .nan")), HasSubstr("duration:"));
  EXPECT_THAT(ErrorOf(With("size: [0.3, 0.4]", "size: 0.3")),
              HasSubstr("agents[0].size: expected [length, width]"));
  EXPECT_THAT(ErrorOf(With("[[0.0, 1.2], [6.0, 1.2]", "[[0.0, 1.2], [6.0, 1.2, 3.0]")),
              HasSubstr("agents[0].futures[0].path[1]: expected a point [x, y]"));
  EXPECT_THAT(ErrorOf(With("type: pedestrian", "type: bicycle")),
              HasSubstr("agents[0].type: must be pedestrian or car, got 'bicycle'"));
  EXPECT_THAT(ErrorOf(With("duration: 10.0", "duration: -1")), HasSubstr("duration: must be > 0"));
  EXPECT_THAT(ErrorOf(With("a_min: -3.0", "a_min: 3.0")), HasSubstr("ego.limits.a_min"));
  EXPECT_THAT(ErrorOf(With("ego:\n", "ego: 3\nego_was:\n")), HasSubstr("ego: expected a mapping"));
}

TEST(ScenarioTest, PathWithOnePointIsRejected) {
  EXPECT_THAT(ErrorOf(With("[[0.0, 1.2], [4.5, 1.2], [5.0, 0.7], [5.0, -2.0]]", "[[0.0, 1.2]]")),
              HasSubstr("bad.yaml: agents[0].futures[1].path: needs at least two points"));
  EXPECT_THAT(ErrorOf(With("[[-8.0, -0.3], [12.0, -0.3]]", "[[-8.0, -0.3]]")),
              HasSubstr("ego.path: needs at least two points"));
  EXPECT_THAT(ErrorOf(With("[[0.0, 1.2], [6.0, 1.2],", "[[0.0, 1.2], [0.0, 1.2],")),
              HasSubstr("agents[0].futures[0].path[1]: repeats the previous point"));
}

TEST(ScenarioTest, ProbabilitiesMustSumToOne) {
  EXPECT_THAT(ErrorOf(With("probability: 0.2", "probability: 0.3")),
              HasSubstr("bad.yaml: agents[0].futures: probabilities sum to 1.1, not 1"));
  EXPECT_THAT(ErrorOf(With("probability: 0.2", "probability: 1.2")),
              HasSubstr("agents[0].futures[1].probability: must lie in [0, 1]"));
  // within 1e-6 is fine
  EXPECT_EQ(ErrorOf(With("probability: 0.2", "probability: 0.2000005")), "");
}

TEST(ScenarioTest, TruthMustNameAFuture) {
  EXPECT_THAT(ErrorOf(With("truth: crosses", "truth: flies")),
              HasSubstr("bad.yaml: agents[0].truth: 'flies' names no future of agent 'ped' "
                        "(walks_on, crosses)"));
}

TEST(ScenarioTest, SceneMustExist) {
  EXPECT_THAT(ErrorOf(With("scene: street", "scene: motorway")),
              AllOf(HasSubstr("bad.yaml: scene:"), HasSubstr("'motorway' does not exist"),
                    HasSubstr("intersection, street")));
  EXPECT_THAT(ErrorOf(With("scene: street", "scene: ../car")), HasSubstr("not a plain name"));
}

TEST(ScenarioTest, PathsOfOneAgentShareTheirStart) {
  EXPECT_THAT(ErrorOf(With("[[0.0, 1.2], [4.5, 1.2]", "[[0.5, 1.2], [4.5, 1.2]")),
              HasSubstr("agents[0].futures[1].path[0]: does not start where "
                        "agents[0].futures[0].path starts (0, 1.2)"));
}

TEST(ScenarioTest, MisspeltKeysAreErrorsOtherUnknownKeysAreIgnored) {
  EXPECT_THAT(ErrorOf(With("probability: 0.8", "porbability: 0.8")),
              HasSubstr("agents[0].futures[0].porbability: unknown key 'porbability' "
                        "(did you mean 'probability'?)"));
  EXPECT_THAT(ErrorOf(With("duration: 10.0", "duration: 10.0\ndurations: 3")),
              HasSubstr("did you mean 'duration'?"));
  EXPECT_THAT(ErrorOf(With("  goal: 18.0", "  goal: 18.0\n  gaol: 1")),
              HasSubstr("ego.gaol: unknown key 'gaol' (did you mean 'goal'?)"));
  EXPECT_THAT(ErrorOf(With("v_max: 2.5", "v_max: 2.5, vmax: 3")), HasSubstr("'v_max'"));
  EXPECT_EQ(ErrorOf(With("duration: 10.0", "duration: 10.0\nauthor: someone\ncolour: red")), "");
}

TEST(ScenarioTest, SpeedKnotsMustBeOrderedAndNonNegative) {
  EXPECT_THAT(ErrorOf(With("[[0.0, 0.7], [2.0, 1.0]]", "[[2.0, 0.7], [2.0, 1.0]]")),
              HasSubstr("agents[0].futures[1].speed[1][0]: times must be strictly increasing"));
  EXPECT_THAT(ErrorOf(With("[[0.0, 0.7], [2.0, 1.0]]", "[[0.0, 0.7], [2.0, -1.0]]")),
              HasSubstr("agents[0].futures[1].speed[1][1]: must be >= 0"));
  EXPECT_THAT(ErrorOf(With("speed: 0.7", "speed: -0.7")),
              HasSubstr("agents[0].futures[0].speed: must be >= 0"));
}

TEST(ScenarioTest, DuplicateNamesAreRejected) {
  EXPECT_THAT(ErrorOf(With("name: crosses", "name: walks_on")),
              HasSubstr("agents[0].futures[1].name: future 'walks_on' is named twice"));
  const std::string two = std::string(kBase) +
                          "  - name: ped\n    type: car\n    size: [1, 1]\n    futures:\n"
                          "      - {name: parked, path: [[0, 0], [1, 0]], speed: 0}\n";
  EXPECT_THAT(ErrorOf(two), HasSubstr("agents[1].name: agent 'ped' is named twice"));
  // the stack's catch-all future takes that name (README "Prediction that follows the
  // observation")
  EXPECT_THAT(ErrorOf(With("name: crosses", "name: catch_all")),
              HasSubstr("agents[0].futures[1].name: 'catch_all' is the name of the stack's "
                        "catch-all future"));
}

// Names are data (FORMATS.md §3): a name a shell or gnuplot would run, or a path would follow
// out of its folder, is refused at parse, naming the field (`twin` exits 2 for InputError).
TEST(ScenarioTest, NamesOutsideTheSafeSetAreRefusedNamingTheField) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"\"a';touch X;'b\"", "'a';touch X;'b'"},
      {"'g\"; x=system(\"touch X\"); y=\"'", "'g\"; x=system(\"touch X\"); y=\"'"},
      {"../../ESCAPED", "'../../ESCAPED'"},
      {"-rf", "'-rf'"},
      {".hidden", "'.hidden'"},
      {"\"a b\"", "'a b'"},
      {"\"a\\nb\"", "'a\\nb'"},  // the message stays one line
      {std::string(65, 'a'), "65 characters"}};
  const std::string rule =
      "must be 1 to 64 characters of A-Z a-z 0-9 _ . -, the first neither "
      "'.' nor '-', got ";
  for (const auto& [yaml, got] : bad) {
    EXPECT_THAT(ErrorOf(With("name: test_scenario", "name: " + yaml)),
                HasSubstr("bad.yaml: name: " + rule + got));
    EXPECT_THAT(ErrorOf(With("  - name: ped", "  - name: " + yaml)),
                HasSubstr("bad.yaml: agents[0].name: " + rule + got));
    EXPECT_THAT(ErrorOf(With("name: crosses", "name: " + yaml)),
                HasSubstr("bad.yaml: agents[0].futures[1].name: " + rule + got));
  }
  // the edges of the set
  EXPECT_EQ(ErrorOf(With("name: test_scenario", "name: " + std::string(64, 'a'))), "");
  EXPECT_EQ(ErrorOf(With("name: test_scenario", "name: A.b-c_9")), "");
  EXPECT_EQ(ErrorOf(With("name: test_scenario", "name: 42")), "");
  EXPECT_THAT(ErrorOf(With("name: test_scenario", "name: ''")),
              HasSubstr("bad.yaml: name: must not be empty"));
}

TEST(ScenarioTest, LoneFutureNeedsNeitherProbabilityNorTruth) {
  const std::string text =
      With("agents:",
           "agents:\n  - name: parked\n    type: car\n    size: [0.58, 0.31]\n"
           "    futures:\n      - {name: stays, path: [[9, 0.3], [8, 0.3]], speed: 0}");
  const Scenario s = Parse(text);
  ASSERT_EQ(s.agents.size(), 2u);
  EXPECT_DOUBLE_EQ(s.agents[0].futures[0].probability, 1.0);
  EXPECT_EQ(s.agents[0].truth, 0);
  EXPECT_DOUBLE_EQ(s.agents[0].Truth().Motion().PoseAt(5.0).x, 9.0);  // speed 0: stays
}

TEST(ScenarioTest, NoiseSeedAndExpectations) {
  const std::string text = std::string(kBase) + R"(observation_noise: {position: 0.05}
seed: 42
expectations:
  - {planner: multi, truth: {ped: crosses}, collided: false, reached_goal: true}
  - {planner: any, truth: any, min_clearance_m: 0.1, max_time_to_goal_s: 12}
)";
  const Scenario s = Parse(text);
  EXPECT_DOUBLE_EQ(s.observation_noise.position, 0.05);
  EXPECT_DOUBLE_EQ(s.observation_noise.heading, 0.0);
  EXPECT_EQ(s.seed, 42u);
  ASSERT_EQ(s.expectations.size(), 2u);
  const Expectation& e0 = s.expectations[0];
  EXPECT_EQ(e0.planner, "multi");
  EXPECT_EQ(e0.collided, false);
  EXPECT_EQ(e0.reached_goal, true);
  EXPECT_TRUE(e0.AppliesTo("multi", {{"ped", "crosses"}}));
  EXPECT_FALSE(e0.AppliesTo("multi", {{"ped", "walks_on"}}));
  EXPECT_FALSE(e0.AppliesTo("conservative", {{"ped", "crosses"}}));
  const Expectation& e1 = s.expectations[1];
  EXPECT_FALSE(e1.planner.has_value());
  EXPECT_FALSE(e1.truth.has_value());
  EXPECT_TRUE(e1.AppliesTo("most_likely", {{"ped", "walks_on"}}));
  EXPECT_EQ(e1.min_clearance_m, 0.1);
  EXPECT_EQ(e1.max_time_to_goal_s, 12.0);
}

TEST(ScenarioTest, BadNoiseSeedAndExpectationsAreNamed) {
  const std::string b = kBase;
  EXPECT_THAT(ErrorOf(b + "observation_noise: {position: -1}\n"),
              HasSubstr("observation_noise.position: must be >= 0"));
  EXPECT_THAT(ErrorOf(b + "seed: -3\n"), HasSubstr("seed: must be >= 0"));
  EXPECT_THAT(ErrorOf(b + "seed: 1.5\n"), HasSubstr("seed: expected a whole number"));
  EXPECT_THAT(ErrorOf(b + "expectations:\n  - {planner: greedy, collided: false}\n"),
              HasSubstr("expectations[0].planner: must be multi, most_likely"));
  EXPECT_THAT(ErrorOf(b + "expectations:\n  - {truth: {bob: crosses}, collided: false}\n"),
              HasSubstr("expectations[0].truth.bob: names no agent of the scenario"));
  EXPECT_THAT(ErrorOf(b + "expectations:\n  - {truth: {ped: flies}, collided: false}\n"),
              HasSubstr("expectations[0].truth.ped: 'flies' names no future of agent 'ped'"));
  EXPECT_THAT(ErrorOf(b + "expectations:\n  - {planner: multi}\n"),
              HasSubstr("expectations[0]: checks nothing"));
  EXPECT_THAT(ErrorOf(b + "expectations:\n  - {collided: maybe}\n"),
              HasSubstr("expectations[0].collided: expected true or false"));
  EXPECT_THAT(ErrorOf(b + "expectations:\n  - {colided: false}\n"),
              HasSubstr("did you mean 'collided'?"));
}

TEST(ScenarioTest, MarginsPerAgentWithDefaultsByTypeAndAnOverride) {
  const std::string car = R"(  - name: car
    type: car
    size: [0.58, 0.31]
    futures:
      - {name: parked, path: [[9.0, 0.3], [8.0, 0.3]], speed: 0.0}
)";
  Scenario s = Parse(std::string(kBase) + car);
  EXPECT_DOUBLE_EQ(s.agents[0].margin, DefaultMargin(AgentKind::kPedestrian));
  EXPECT_DOUBLE_EQ(s.agents[1].margin, DefaultMargin(AgentKind::kCar));
  EXPECT_GT(DefaultMargin(AgentKind::kPedestrian), DefaultMargin(AgentKind::kCar));
  s = Parse(With("    type: pedestrian", "    type: pedestrian\n    margin: 0.3") + car);
  EXPECT_DOUBLE_EQ(s.agents[0].margin, 0.3);
  OverrideMargins(s, 0.05);
  EXPECT_DOUBLE_EQ(s.agents[0].margin, 0.05);
  EXPECT_DOUBLE_EQ(s.agents[1].margin, 0.05);
  EXPECT_THROW(OverrideMargins(s, -0.1), std::invalid_argument);
  EXPECT_THROW(OverrideMargins(s, std::nan("")), std::invalid_argument);
  EXPECT_THROW(OverrideMargins(s, HUGE_VAL), std::invalid_argument);
  EXPECT_THAT(ErrorOf(With("    type: pedestrian", "    type: pedestrian\n    margin: -1")),
              HasSubstr("agents[0].margin: must be >= 0"));
  EXPECT_THAT(ErrorOf(With("    type: pedestrian", "    type: pedestrian\n    margn: 1")),
              HasSubstr("did you mean 'margin'?"));
}

// Issue #18: a margin of 1e13 was accepted and stopped the run mid-way on an internal planner
// field (futures[0].obstacles[0].samples[0].s_lo); it is bounded where it is read.
TEST(ScenarioTest, MarginsAreBoundedWhereTheyAreRead) {
  const std::string with_margin = "    type: pedestrian\n    margin: ";
  EXPECT_EQ(ErrorOf(With("    type: pedestrian", with_margin + "5")), "");
  EXPECT_THAT(ErrorOf(With("    type: pedestrian", with_margin + "1e13")),
              HasSubstr("bad.yaml: agents[0].margin: must be at most 5 m (scenario limit)"));
  Scenario s = Parse(kBase);
  OverrideMargins(s, 5.0);
  EXPECT_DOUBLE_EQ(s.agents[0].margin, 5.0);
  EXPECT_THROW(OverrideMargins(s, 5.0001), std::invalid_argument);
  EXPECT_THROW(OverrideMargins(s, 1e13), std::invalid_argument);
}

// Issue #18: a list as a key of an expectation's truth ended the load with exit 1 (yaml-cpp's
// own conversion error), not an input error naming the field.
TEST(ScenarioTest, ANonScalarKeyInAnExpectationsTruthNamesTheField) {
  const std::string b = kBase;
  for (const char* key : {"[ped, x]", "{ped: x}"}) {
    EXPECT_THAT(
        ErrorOf(b + "expectations:\n  - {truth: {" + key + ": crosses}, collided: false}\n"),
        HasSubstr("bad.yaml: expectations[0].truth: keys must be agent names"))
        << key;
  }
}

TEST(ScenarioTest, ExpectationsOfStoppingBrakingAndRelativeTime) {
  const Scenario s = Parse(std::string(kBase) + R"(expectations:
  - planner: multi
    truth: {ped: walks_on}
    min_speed_at_least_mps: 1.2
    stopped: false
    time_to_goal_vs: {planner: conservative, at_most_ratio: 0.9}
  - planner: most_likely
    max_brake_decel_at_most_mps2: 3.5
    any_of:
      - {collided: true}
      - {max_brake_decel_at_least_mps2: 2.5, stopped: true}
)");
  ASSERT_EQ(s.expectations.size(), 2u);
  const Expectation& a = s.expectations[0];
  EXPECT_EQ(a.min_speed_at_least_mps, 1.2);
  EXPECT_EQ(a.stopped, false);
  ASSERT_TRUE(a.time_to_goal_vs.has_value());
  EXPECT_EQ(a.time_to_goal_vs->planner, "conservative");
  EXPECT_DOUBLE_EQ(a.time_to_goal_vs->at_most_ratio, 0.9);
  const Expectation& b = s.expectations[1];
  EXPECT_EQ(b.max_brake_decel_at_most_mps2, 3.5);
  ASSERT_EQ(b.any_of.size(), 2u);
  EXPECT_EQ(b.any_of[0].collided, true);
  EXPECT_EQ(b.any_of[1].max_brake_decel_at_least_mps2, 2.5);
  EXPECT_EQ(b.any_of[1].stopped, true);

  const std::string e = std::string(kBase) + "expectations:\n  - ";
  EXPECT_THAT(ErrorOf(e + "{min_speed_at_least_mps: -1}\n"),
              HasSubstr("expectations[0].min_speed_at_least_mps: must be >= 0"));
  EXPECT_THAT(ErrorOf(e + "{stopped: often}\n"),
              HasSubstr("expectations[0].stopped: expected true or false"));
  EXPECT_THAT(ErrorOf(e + "{time_to_goal_vs: conservative}\n"),
              HasSubstr("expectations[0].time_to_goal_vs: expected {planner: P"));
  EXPECT_THAT(ErrorOf(e + "{time_to_goal_vs: {planner: conservative}}\n"),
              HasSubstr("expectations[0].time_to_goal_vs.at_most_ratio: missing"));
  EXPECT_THAT(ErrorOf(e + "{any_of: [{planner: multi}]}\n"),
              HasSubstr("expectations[0].any_of[0].planner: belongs to the expectation"));
  EXPECT_THAT(ErrorOf(e + "{any_of: [{}]}\n"), HasSubstr("expectations[0].any_of[0]: checks nothing"));
}

TEST(ScenarioTest, RobustnessExpectationsNameTheirPerturbation) {
  const Scenario s = Parse(std::string(kBase) + R"(expectations:
  - planner: multi
    perturbation: {latency: 0.1, speed: 1.3}
    at_fault_collided: false
    min_time_to_collision_s: 0.5
  - {perturbation: {shift: -0.5, noise: 2}, any_of: [{at_fault_collided: false}]}
  - {collided: false}
)");
  ASSERT_EQ(s.expectations.size(), 3u);
  const RunPerturbation& p = s.expectations[0].perturbation;
  EXPECT_EQ(p.latency_s, 0.1);
  EXPECT_EQ(p.speed_scale, 1.3);
  EXPECT_FALSE(p.shift_s || p.noise_scale);
  EXPECT_EQ(p.Describe(), "latency 0.1 s, speed x1.3");
  EXPECT_EQ(s.expectations[0].at_fault_collided, false);
  EXPECT_EQ(s.expectations[0].min_time_to_collision_s, 0.5);
  EXPECT_EQ(s.expectations[1].perturbation.Describe(), "shift -0.5 s, noise x2");
  EXPECT_EQ(s.expectations[1].any_of[0].at_fault_collided, false);
  EXPECT_FALSE(s.expectations[2].perturbation.Any());  // the scenario as written
  EXPECT_EQ(s.expectations[2].perturbation.Describe(), "none");

  // each bad entry and what its error names
  const std::pair<const char*, const char*> bad[] = {
      {"{perturbation: {latency: 2}, collided: false}",
       "expectations[0].perturbation.latency: must lie in [0, 1] s"},
      {"{perturbation: {latency: -0.1}, collided: false}",
       "expectations[0].perturbation.latency: must lie in [0, 1] s"},
      {"{perturbation: {speed: 0}, collided: false}",
       "expectations[0].perturbation.speed: must be > 0"},
      {"{perturbation: {shift: .nan}, collided: false}",
       "expectations[0].perturbation.shift: expected a finite number"},
      {"{perturbation: {noise: -1}, collided: false}",
       "expectations[0].perturbation.noise: must be >= 0"},
      {"{perturbation: {}, collided: false}", "expectations[0].perturbation: perturbs nothing"},
      {"{perturbation: 0.1, collided: false}", "expectations[0].perturbation: expected a mapping"},
      {"{perturbation: {latnecy: 0.1}, collided: false}", "did you mean 'latency'?"},
      {"{perturbation: {latency: 0.1}}", "expectations[0]: checks nothing"},
      {"{any_of: [{perturbation: {speed: 2}, collided: false}]}",
       "expectations[0].any_of[0].perturbation: belongs to the expectation"},
      {"{at_fault_collided: 0}", "expectations[0].at_fault_collided: expected true or false"},
      {"{min_time_to_collision_s: -1}", "expectations[0].min_time_to_collision_s: must be >= 0"},
  };
  for (const auto& [entry, message] : bad) {
    EXPECT_THAT(ErrorOf(std::string(kBase) + "expectations:\n  - " + entry + "\n"),
                HasSubstr(message))
        << entry;
  }
}

TEST(ScenarioTest, TruthCanBeOverridden) {
  Scenario s = Parse(kBase);
  OverrideTruth(s, "ped", "walks_on");
  EXPECT_EQ(s.agents[0].Truth().name, "walks_on");
  EXPECT_THROW(OverrideTruth(s, "ped", "flies"), std::invalid_argument);
  EXPECT_THROW(OverrideTruth(s, "bob", "walks_on"), std::invalid_argument);
}

TEST(ScenarioTest, UnreadableFileIsNamed) {
  try {
    LoadScenario("/nonexistent/dir/x.yaml", ModelsDir());
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/dir/x.yaml: cannot read the file"));
  }
}

// every shipped scenario loads, and every future of every agent can be played as the truth
class ShippedScenarioTest : public testing::MujocoTest,
                            public ::testing::WithParamInterface<const char*> {};

TEST_P(ShippedScenarioTest, LoadsAndEveryFutureIsPlayable) {
  const fs::path file = ModelsDir() / "scenarios" / (std::string(GetParam()) + ".yaml");
  Scenario s = LoadScenario(file, ModelsDir());
  EXPECT_EQ(s.name, GetParam());
  EXPECT_EQ(s.source, file);
  EXPECT_FALSE(s.expectations.empty());
  World w(ModelsDir(), s.scene_file, s.Bodies());
  const planner::Point2 start = s.ego.path.PointAt(0.0);
  for (size_t i = 0; i < s.agents.size(); ++i) {
    for (const AgentFuture& f : s.agents[i].futures) {
      OverrideTruth(s, s.agents[i].name, f.name);
      const planner::AgentMotion motion = s.agents[i].Truth().Motion();
      for (double t = 0.0; t <= s.duration; t += 0.5) {
        const planner::Pose2 p = motion.PoseAt(t);
        EXPECT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.heading));
      }
      w.SetAgentMotion(static_cast<int>(i), motion);
    }
  }
  // agents do not start on top of the ego
  w.Reset({start.x(), start.y(), s.ego.path.HeadingAt(0.0)}, s.ego.speed);
  for (int i = 0; i < w.agent_count(); ++i) EXPECT_GT(w.Clearance(i), 0.5) << s.agents[i].name;
  const StepReport r = w.Step(200);
  EXPECT_FALSE(r.AnyContact());
}

INSTANTIATE_TEST_SUITE_P(Shipped, ShippedScenarioTest,
                         ::testing::Values("pedestrian_may_cross", "oncoming_may_turn",
                                           "crossing_car_may_yield", "five_agents"));

TEST(ShippedScenarios, FiveAgentsHasFourJointFutures) {
  const Scenario s = LoadScenario(ModelsDir() / "scenarios" / "five_agents.yaml", ModelsDir());
  size_t joint = 1;
  for (const auto& a : s.agents) joint *= a.futures.size();
  EXPECT_EQ(s.agents.size(), 5u);
  EXPECT_EQ(joint, 4u);
}

}  // namespace
}  // namespace ddp::twin
