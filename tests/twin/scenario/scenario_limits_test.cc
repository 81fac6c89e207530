// The scenario limits (twin/scenario/scenario_limits.h): a value just inside each limit loads, one just
// outside is an InputError naming the field and the limit, and the reproducers of issue #12
// (a duration that overflowed the tick count, a 1e20 m agent that hung MuJoCo, a 1e6 m/s
// start, path points at 1e12 m, a million joint futures) are refused at load.

#include "twin/scenario/scenario_limits.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

#include "planner/core/problem_validation.h"
#include "twin/io/model_paths.h"
#include "twin/scenario/scenario.h"
#include "twin/io/yaml_fields.h"

namespace ddp::twin {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
namespace lim = scenario_limits;

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// One agent: `futures` futures (equally likely) from (x, 1.2), each a straight path of
// `points` points, at `speed`, size [length, width].
std::string Agent(const std::string& name, int futures, double x = 0.0, int points = 2,
                  const std::string& speed = "1.0", double length = 0.3, double width = 0.3) {
  std::string s = "  - name: " + name + "\n    type: pedestrian\n    size: [" + Num(length) + ", " +
                  Num(width) + "]\n    futures:\n";
  for (int j = 0; j < futures; ++j) {
    s += "      - name: f" + std::to_string(j) + "\n";
    if (futures > 1) s += "        probability: " + Num(1.0 / futures) + "\n";
    s += "        path: [[" + Num(x) + ", 1.2]";
    for (int k = 1; k < points; ++k) {
      s += ", [" + Num(x + 0.01 * k) + ", " + Num(1.2 - 0.01 * k * (j + 1)) + "]";
    }
    s += "]\n        speed: " + speed + "\n";
  }
  if (futures > 1) s += "    truth: f0\n";
  return s;
}

// A scenario on the street; `ego_path` and the agents' text as given.
std::string Scenario(const std::string& duration = "10.0", const std::string& speed = "1.5",
                     const std::string& agents = "", const std::string& extra = "",
                     const std::string& ego_path = "[[-8.0, -0.3], [12.0, -0.3]]",
                     const std::string& goal = "18.0") {
  return "name: limits\nscene: street\nduration: " + duration + "\nego:\n  path: " + ego_path +
         "\n  speed: " + speed + "\n  goal: " + goal + "\n" +
         (agents.empty() ? "" : "agents:\n" + agents) + extra;
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseScenario(text, "lim.yaml", ModelsDir());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The error names the file, the field and that a scenario limit was hit.
::testing::Matcher<std::string> Names(const std::string& field) {
  return AllOf(HasSubstr("lim.yaml: " + field + ": "), HasSubstr("scenario limit"));
}

TEST(ScenarioLimitsTest, Duration) {
  EXPECT_EQ(ErrorOf(Scenario(Num(lim::kMaxDuration))), "");
  EXPECT_THAT(ErrorOf(Scenario("300.001")), Names("duration"));
  EXPECT_THAT(ErrorOf(Scenario("42949673")), AllOf(Names("duration"), HasSubstr("300 s")));
  EXPECT_THAT(ErrorOf(Scenario("1e9")), Names("duration"));
  // the "runs for hours": the duration is refused before the unreachable goal
  EXPECT_THAT(ErrorOf(Scenario("42949672", "1.5", "", "", "[[-8.0, -0.3], [12.0, -0.3]]", "1e6")),
              Names("duration"));
}

TEST(ScenarioLimitsTest, EgoSpeedAndGoal) {
  EXPECT_EQ(ErrorOf(Scenario("10.0", Num(lim::kMaxEgoSpeed))), "");
  EXPECT_THAT(ErrorOf(Scenario("10.0", "10.01")), Names("ego.speed"));
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1e6")), AllOf(Names("ego.speed"), HasSubstr("[0, 10]")));
  // a goal past the path's end (20 m) is never reached: the run would only end at duration
  EXPECT_EQ(ErrorOf(Scenario("10.0", "1.5", "", "", "[[-8.0, -0.3], [12.0, -0.3]]", "20")), "");
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", "", "", "[[-8.0, -0.3], [12.0, -0.3]]", "20.5")),
              AllOf(HasSubstr("lim.yaml: ego.goal: lies beyond the end of ego.path (20 m)")));
}

TEST(ScenarioLimitsTest, PathCoordinatesAndPoints) {
  const std::string far = Num(lim::kMaxCoordinate);
  EXPECT_EQ(ErrorOf(Scenario("10.0", "1.5", "", "", "[[-" + far + ", -0.3], [" + far + ", -0.3]]",
                             "18.0")),
            "");
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", "", "", "[[-8.0, -0.3], [1000.5, -0.3]]")),
              AllOf(Names("ego.path[1][0]"), HasSubstr("[-1000, 1000] m")));
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", "", "", "[[1e12, -0.3], [12.0, -0.3]]")),
              Names("ego.path[0][0]"));
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", "", "", "[[-8.0, -1e12], [12.0, -0.3]]")),
              Names("ego.path[0][1]"));
  const int n = static_cast<int>(lim::kMaxPathPoints);
  EXPECT_EQ(ErrorOf(Scenario("10.0", "1.5", Agent("a", 1, 0.0, n))), "");
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", Agent("a", 1, 0.0, n + 1))),
              AllOf(Names("agents[0].futures[0].path"), HasSubstr("1001 points")));
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", Agent("a", 1, 1e12))),
              Names("agents[0].futures[0].path[0][0]"));
}

TEST(ScenarioLimitsTest, AgentSizes) {
  EXPECT_EQ(ErrorOf(Scenario("10.0", "1.5",
                             Agent("a", 1, 0, 2, "1.0", lim::kMaxAgentSize, lim::kMinAgentSize))),
            "");
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", Agent("a", 1, 0, 2, "1.0", 6.01, 0.3))),
              AllOf(Names("agents[0].size[0]"), HasSubstr("[0.02, 6] m")));
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", Agent("a", 1, 0, 2, "1.0", 0.3, 0.019))),
              Names("agents[0].size[1]"));
  // the issue's: 1e20 m hung MuJoCo's collision search, 1e8 m ended in a physics error
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", Agent("a", 1, 0, 2, "1.0", 0.58, 1e20))),
              Names("agents[0].size[1]"));
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", Agent("a", 1, 0, 2, "1.0", 0.3, 1e8))),
              Names("agents[0].size[1]"));
}

TEST(ScenarioLimitsTest, AgentSpeedsAndKnots) {
  EXPECT_EQ(ErrorOf(Scenario("10.0", "1.5", Agent("a", 1, 0, 2, Num(lim::kMaxAgentSpeed)))), "");
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", Agent("a", 1, 0, 2, "15.1"))),
              AllOf(Names("agents[0].futures[0].speed"), HasSubstr("m/s")));
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", Agent("a", 1, 0, 2, "[[0, 1], [2, 16]]"))),
              Names("agents[0].futures[0].speed[1][1]"));
  EXPECT_EQ(ErrorOf(Scenario("10.0", "1.5", Agent("a", 1, 0, 2, "[[0, 1], [3600, 2]]"))), "");
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", Agent("a", 1, 0, 2, "[[0, 1], [3601, 2]]"))),
              Names("agents[0].futures[0].speed[1][0]"));
  auto knots = [](int n) {
    std::string s = "[";
    for (int k = 0; k < n; ++k) s += (k ? ", [" : "[") + std::to_string(k) + ", 1]";
    return s + "]";
  };
  const int n = static_cast<int>(lim::kMaxSpeedKnots);
  EXPECT_EQ(ErrorOf(Scenario("10.0", "1.5", Agent("a", 1, 0, 2, knots(n)))), "");
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", Agent("a", 1, 0, 2, knots(n + 1)))),
              AllOf(Names("agents[0].futures[0].speed"), HasSubstr("1001 knots")));
}

TEST(ScenarioLimitsTest, AgentsFuturesAndJointFutures) {
  std::string many;
  for (size_t i = 0; i < lim::kMaxAgents; ++i) many += Agent("a" + std::to_string(i), 1, i * 0.5);
  EXPECT_EQ(ErrorOf(Scenario("10.0", "1.5", many)), "");
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", many + Agent("extra", 1, 40.0))),
              AllOf(Names("agents"), HasSubstr("33 agents")));

  EXPECT_EQ(ErrorOf(Scenario("10.0", "1.5", Agent("a", lim::kMaxFuturesPerAgent))), "");
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", Agent("a", lim::kMaxFuturesPerAgent + 1))),
              AllOf(Names("agents[0].futures"), HasSubstr("9 futures")));

  // 2^6 = 64 joint futures load, 2^7 do not
  std::string six;
  for (int i = 0; i < 6; ++i) six += Agent("u" + std::to_string(i), 2, i * 2.0);
  EXPECT_EQ(ErrorOf(Scenario("10.0", "1.5", six)), "");
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", six + Agent("u6", 2, 14.0))),
              AllOf(Names("agents"), HasSubstr("128 joint futures")));
  // 6 agents x 64 joint futures = 384 is the most; a seventh agent of one future is one too
  // many (conservative's problem would hold up to 7 x 64 x 26 obstacles, past the planner's)
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", six + Agent("single", 1, 14.0))),
              AllOf(Names("agents"), HasSubstr("7 agents × 64 joint futures"),
                    HasSubstr("limit of 384")));

  // the 10 agents x 4 futures: 1048576 joint futures ran past 60 s and 7.5 GB;
  // now refused at load, at once
  std::string ten;
  for (int i = 0; i < 10; ++i) ten += Agent("p" + std::to_string(i), 4, i * 2.0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", ten)),
              AllOf(Names("agents"), HasSubstr("1048576 joint futures")));
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 1.0);
}

TEST(ScenarioLimitsTest, NoiseAndLocalisation) {
  EXPECT_EQ(ErrorOf(Scenario("10.0", "1.5", "", "observation_noise: {position: 1, heading: 3}\n")),
            "");
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", "", "observation_noise: {position: 1.5}\n")),
              Names("observation_noise.position"));
  EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", "", "observation_noise: {heading: 4}\n")),
              Names("observation_noise.heading"));
  EXPECT_EQ(ErrorOf(Scenario("10.0", "1.5", "",
                             "localisation: {rate_hz: 1000, position_noise: 1, heading_noise: 3,"
                             " latency_s: 10}\n")),
            "");
  for (const char* bad :
       {"rate_hz: 1001", "position_noise: 2", "heading_noise: 3.2", "latency_s: 10.5"}) {
    const std::string field = std::string(bad).substr(0, std::string(bad).find(':'));
    EXPECT_THAT(ErrorOf(Scenario("10.0", "1.5", "", "localisation: {" + std::string(bad) + "}\n")),
                Names("localisation." + field));
  }
}

// One validation (issue #12): the ego's limits and weights go through the planner's own
// ValidateLimits/ValidateWeights, so the twin refuses w_j: 0 and v_max: 1e300 as `plan` does,
// with the planner's reason, under the scenario's field.
std::string PlannerReason(const std::function<void()>& validate) {
  try {
    validate();
  } catch (const planner::ValidationError& e) {
    return e.reason();
  }
  return "";
}

TEST(ScenarioLimitsTest, EgoLimitsAndWeightsAreThePlannersValidation) {
  const std::string path = "[[-8.0, -0.3], [12.0, -0.3]]";
  auto with = [&](const std::string& block) {
    return ErrorOf(Scenario("10.0", "1.5", "", "", path + "\n  " + block));
  };
  planner::Limits fast;
  fast.v_max = 1e300;
  const std::string v_reason = PlannerReason([&] { planner::ValidateLimits(fast); });
  ASSERT_NE(v_reason, "");
  EXPECT_EQ(with("limits: {v_max: 1e300}"), "lim.yaml: ego.limits.v_max: " + v_reason);
  planner::Weights no_jerk;
  no_jerk.w_j = 0.0;
  const std::string j_reason = PlannerReason([&] { planner::ValidateWeights(no_jerk); });
  ASSERT_NE(j_reason, "");
  EXPECT_EQ(with("weights: {w_j: 0}"), "lim.yaml: ego.weights.w_j: " + j_reason);
  EXPECT_THAT(with("limits: {a_min: 1}"), HasSubstr("lim.yaml: ego.limits.a_min: "));
  EXPECT_THAT(with("weights: {v_ref: -1}"), HasSubstr("lim.yaml: ego.weights.v_ref: "));
  // just inside the planner's ranges
  EXPECT_EQ(with("limits: {v_max: " + Num(planner::kMaxSpeed) + "}"), "");
  EXPECT_EQ(with("weights: {w_j: " + Num(planner::kMinJerkWeight) + "}"), "");
}

TEST(ScenarioLimitsTest, TheShippedScenariosAreWellInside) {
  // the limits are about ten times the largest shipped values: every shipped file loads
  int shipped = 0;
  for (const auto& entry : std::filesystem::directory_iterator(ModelsDir() / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    ++shipped;
    EXPECT_NO_THROW(LoadScenario(entry.path(), ModelsDir())) << entry.path();
  }
  EXPECT_GE(shipped, 4);
}

}  // namespace
}  // namespace ddp::twin
