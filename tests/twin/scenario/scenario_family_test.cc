#include "twin/scenario/scenario_family.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "tests/twin/crossing_scenario.h"
#include "twin/io/input_error.h"
#include "twin/io/model_paths.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {
namespace {

using ::testing::HasSubstr;

// tests/twin/crossing_scenario.h with a parameter of each mode.
constexpr const char* kParameters = R"(family:
  parameters:
    - name: ped_start
      fields: ["agents[0].futures[*].path[0][0]"]
      min: 2.5
      max: 3.5
      step: 0.05
    - name: ped_speed
      fields: ["agents[0].futures[*].speed"]
      min: 0.8
      max: 1.2
    - name: walk_later
      mode: offset
      fields: ["ego.path[0][0]"]
      min: -0.2
      max: 0.2
      step: 0.1
    - name: crosses_prior
      mode: prior
      fields: ["agents[0].futures[1].probability"]
      min: 0.1
      max: 0.4
      step: 0.05
    - name: ego_speed
      fields: [ego.speed]
      choices: [1.2, 1.35, 1.5]
)";

std::string FamilyText(const std::string& parameters = kParameters) {
  return testing::CrossingScenarioYaml("fam", "4.0", "crosses") + parameters;
}

ScenarioFamily Family(const std::string& parameters = kParameters) {
  return ScenarioFamily::Parse(FamilyText(parameters), "fam.yaml", ModelsDir());
}

// The InputError's message for a family with `from` replaced by `to` in kParameters.
std::string ErrorOf(const std::string& from, const std::string& to) {
  std::string p = kParameters;
  const size_t at = p.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) p.replace(at, from.size(), to);
  try {
    Family(p);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << to;
  return "";
}

TEST(ScenarioFamily, ResolvesEveryFieldItsPathsName) {
  const ScenarioFamily f = Family();
  EXPECT_EQ(f.name(), "fam");
  ASSERT_EQ(f.parameters().size(), 5u);
  const FamilyParameter& start = f.parameters()[0];
  ASSERT_EQ(start.fields.size(), 2u);  // [*] over both futures
  EXPECT_EQ(start.fields[0].path, "agents[0].futures[0].path[0][0]");
  EXPECT_EQ(start.fields[1].path, "agents[0].futures[1].path[0][0]");
  EXPECT_EQ(start.fields[1].base_text, "3.0");
  EXPECT_EQ(start.decimals, 2);
  EXPECT_FALSE(f.parameters()[1].decimals);  // continuous: written in full
  EXPECT_EQ(f.parameters()[3].mode, FamilyMode::kPrior);
  ASSERT_EQ(f.parameters()[3].siblings.size(), 1u);
  EXPECT_EQ(f.parameters()[3].siblings[0].path, "agents[0].futures[0].probability");
}

TEST(ScenarioFamily, AVariantIsAPureFunctionOfTheSeedAndIndex) {
  const ScenarioFamily f = Family();
  const FamilyVariant v = f.Variant(42, 7, 10);
  EXPECT_EQ(v.name, "fam-0007");
  EXPECT_EQ(f.Variant(42, 7, 10).text, v.text);
  EXPECT_EQ(Family().Variant(42, 7, 10).text, v.text);  // a fresh parse of the same file
  EXPECT_EQ(f.Variant(42, 7, 500).text, v.text);        // the count does not change it
  EXPECT_NE(f.Variant(43, 7, 10).text, v.text);
  EXPECT_NE(f.Variant(42, 8, 10).text, v.text);
  EXPECT_EQ(f.Variant(1, 3, 12345).name, "fam-00003");  // as wide as the largest index
}

TEST(ScenarioFamily, EveryVariantIsAValidScenarioWithinItsRanges) {
  const ScenarioFamily f = Family();
  for (size_t i = 0; i < 40; ++i) {
    const FamilyVariant v = f.Variant(5, i, 40);
    const Scenario s = ParseScenario(v.text, v.name + ".yaml", ModelsDir());
    EXPECT_EQ(s.name, v.name);
    const ScenarioAgent& ped = s.agents[0];
    const double x = ped.futures[0].path.points().front().x();
    EXPECT_GE(x, 2.5);
    EXPECT_LE(x, 3.5);
    // on the 0.05 grid, written with its two decimals
    EXPECT_NEAR(std::remainder(x - 2.5, 0.05), 0.0, 1e-9) << v.values[0];
    EXPECT_EQ(ped.futures[1].path.points().front().x(), x);  // [*]: both futures alike
    const double v0 = ped.futures[0].speed.knots().front().v;
    EXPECT_GE(v0, 0.8);
    EXPECT_LE(v0, 1.2);
    // prior: the sum stays 1 and the drawn value is the crossing's
    const double p = ped.futures[1].probability;
    EXPECT_GE(p, 0.1 - 1e-12);
    EXPECT_LE(p, 0.4 + 1e-12);
    EXPECT_NEAR(ped.futures[0].probability + p, 1.0, 1e-12);
    // offset: the base 0.9 plus a multiple of 0.1 in [-0.2, 0.2]
    const double ego_x = s.ego.path.points().front().x();
    EXPECT_NEAR(std::remainder(ego_x - 0.9, 0.1), 0.0, 1e-9);
    EXPECT_LE(std::abs(ego_x - 0.9), 0.2 + 1e-9);
    EXPECT_TRUE(s.ego.speed == 1.2 || s.ego.speed == 1.35 || s.ego.speed == 1.5) << s.ego.speed;
    EXPECT_THAT(v.text, HasSubstr("ego_speed="));
  }
}

TEST(ScenarioFamily, OffsetsAndStepsAreWrittenInTheirOwnDigits) {
  const FamilyVariant v = Family().Variant(3, 0, 1);
  // "0.9 + 0.1" is written 1.0, never 0.9999999999999999
  EXPECT_THAT(v.text, ::testing::Not(HasSubstr("99999")));
  EXPECT_THAT(v.text, ::testing::Not(HasSubstr("family:")));  // the variant is a scenario
}

// One bad family: kParameters with `from` replaced by `to`, and what the message must say.
struct BadFamily {
  const char* label;
  const char* from;
  const char* to;
  const char* message;
};

class ScenarioFamilyBadTest : public ::testing::TestWithParam<BadFamily> {};

TEST_P(ScenarioFamilyBadTest, IsRefusedNamingTheField) {
  const BadFamily& c = GetParam();
  EXPECT_THAT(ErrorOf(c.from, c.to), HasSubstr(c.message));
}

std::string Label(const ::testing::TestParamInfo<BadFamily>& info) { return info.param.label; }

// min > max, non-finite, outside the scenario limits (the scenario's own message), a prior
// outside [0, 1], a step of 0
INSTANTIATE_TEST_SUITE_P(
    Ranges, ScenarioFamilyBadTest,
    ::testing::Values(
        BadFamily{"MinAboveMax", "max: 3.5", "max: 2.0",
                  "fam.yaml: family.parameters[0].max: must be >= min (2.5), got 2"},
        BadFamily{"Infinite", "max: 3.5", "max: .inf", "parameters[0].max: expected a finite"},
        BadFamily{"NaN", "min: 2.5", "min: .nan", "parameters[0].min: expected a finite number"},
        BadFamily{"AboveTheLimit", "max: 1.2", "max: 20",
                  "family.parameters[1].max: ped_speed=20 makes no valid scenario: "
                  "agents[0].futures[0].speed: must lie in [0, 15] m/s (scenario limit)"},
        BadFamily{"AChoiceAboveTheLimit", "choices: [1.2, 1.35, 1.5]", "choices: [1.2, 11]",
                  "family.parameters[4].choices[1]: ego_speed=11.0 makes no valid "
                  "scenario: ego.speed: must lie in [0, 10] m/s"},
        BadFamily{"PriorAboveOne", "max: 0.4", "max: 1.5",
                  "family.parameters[3].max: a probability must lie in [0, 1]"},
        BadFamily{"StepZero", "step: 0.1", "step: 0", "family.parameters[2].step: must be > 0"}),
    Label);

// paths that name no field, or no number
INSTANTIATE_TEST_SUITE_P(
    Paths, ScenarioFamilyBadTest,
    ::testing::Values(
        BadFamily{"NoSuchKey", "[ego.speed]", "[ego.sped]",
                  "family.parameters[4].fields[0]: names no field of the scenario: 'ego' has "
                  "no 'sped'"},
        BadFamily{"IndexOutOfRange", "agents[0].futures[*].speed", "agents[0].futures[2].speed",
                  "'agents[0].futures' has 2 elements, no [2]"},
        BadFamily{"AList", "[ego.speed]", "[ego.path]", "is a list, not a number"},
        BadFamily{"Text", "[ego.speed]", "[\"agents[0].name\"]", "'ped', not a number"},
        BadFamily{"EmptyKey", "[ego.speed]", "[\"ego..speed\"]", "is no field path"},
        BadFamily{"BadIndex", "[ego.speed]", "[\"ego.path[x]\"]", "neither an index nor [*]"},
        BadFamily{"PriorOfNoProbability", "agents[0].futures[1].probability", "ego.speed",
                  "a prior names one future's probability"}),
    Label);

// the block's own keys
INSTANTIATE_TEST_SUITE_P(
    Keys, ScenarioFamilyBadTest,
    ::testing::Values(
        BadFamily{"Misspelt", "step: 0.05", "stepp: 0.05",
                  "family.parameters[0].stepp: unknown key 'stepp' (did you mean 'step'?)"},
        BadFamily{"Mode", "mode: offset", "mode: add",
                  "family.parameters[2].mode: must be set, offset or prior"},
        BadFamily{"NameTwice", "name: ego_speed", "name: ped_start", "is named twice"},
        BadFamily{"FieldTwice", "[ego.speed]", "[\"agents[0].futures[0].path[0][0]\"]",
                  "is parameter 'ped_start''s too"},
        BadFamily{"ChoicesAndRange", "choices: [1.2, 1.35, 1.5]", "choices: [1.2]\n      min: 1.0",
                  "not both"}),
    Label);

TEST(ScenarioFamily, AScenarioWithoutTheBlockIsNoFamily) {
  try {
    ScenarioFamily::Parse(testing::CrossingScenarioYaml("fam", "4.0", "crosses"), "fam.yaml",
                          ModelsDir());
    ADD_FAILURE() << "a scenario without the block is no family";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("fam.yaml: family: missing"));
  }
}

TEST(ScenarioFamily, AVariantThatBreaksTheScenarioNamesItsValues) {
  // each bound alone is fine; together the path gets shorter than the goal is far
  const std::string p = R"(family:
  parameters:
    - name: a
      mode: offset
      fields: ["ego.path[0][0]"]
      choices: [0, 5.0]
    - name: b
      fields: [ego.goal]
      choices: [7.0, 9.0]
)";
  const ScenarioFamily f = Family(p);
  bool failed = false;
  for (size_t i = 0; i < 20 && !failed; ++i) {
    try {
      f.Variant(0, i, 20);
    } catch (const InputError& e) {
      failed = true;
      EXPECT_THAT(e.what(), HasSubstr("fam.yaml: variant " + std::to_string(i) + " (a="));
      EXPECT_THAT(e.what(),
                  HasSubstr("is no valid scenario: ego.goal: lies beyond the end of ego.path"));
    }
  }
  EXPECT_TRUE(failed) << "some of 20 variants draw a=5.0, b=9.0";
}

}  // namespace
}  // namespace ddp::twin
