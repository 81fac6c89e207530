#include "twin/scenario/prediction_settings.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "twin/io/input_error.h"

namespace ddp::twin {
namespace {

using ::testing::HasSubstr;

planner::PredictionParams Parse(const std::string& yaml) {
  const Field root = Field::Parse(yaml, "s.yaml");
  return ParsePrediction(root.Find("prediction"));
}

std::string ErrorOf(const std::string& yaml) {
  try {
    Parse(yaml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(PredictionSettings, NoBlockGivesTheDefaultsAndKeysReplaceThem) {
  const planner::PredictionParams defaults;
  const planner::PredictionParams none = Parse("name: x\n");
  EXPECT_EQ(none.gate.enter, defaults.gate.enter);
  EXPECT_EQ(none.band.sigmas, defaults.band.sigmas);
  const planner::PredictionParams p = Parse(
      "prediction:\n  model_error: 0.05\n  tracker: {acceleration_noise: 2}\n"
      "  band: {sigmas: 3, rate_error: 0.2}\n  gate: {enter: 20, exit: 10, cycles: 5}\n"
      "  rate: {noise: 0.2}\n");
  EXPECT_EQ(p.model_error, 0.05);
  EXPECT_EQ(p.tracker.acceleration_noise, 2.0);
  EXPECT_EQ(p.tracker.position_floor, defaults.tracker.position_floor);
  EXPECT_EQ(p.band.sigmas, 3.0);
  EXPECT_EQ(p.band.rate_error, 0.2);
  EXPECT_EQ(p.gate.enter, 20.0);
  EXPECT_EQ(p.gate.exit, 10.0);
  EXPECT_EQ(p.gate.cycles, 5);
  EXPECT_EQ(p.rate.noise, 0.2);
}

// issue #19: bad tracker or gate values (negative, non-finite, a gate of 0) name the field
TEST(PredictionSettings, BadValuesNameTheFileAndField) {
  EXPECT_THAT(ErrorOf("prediction: {gate: {enter: 0}}"),
              HasSubstr("s.yaml: prediction: gate.enter must be > 0"));
  EXPECT_THAT(ErrorOf("prediction: {gate: {enter: 5, exit: 6}}"),
              HasSubstr("s.yaml: prediction: gate.exit must be <= enter"));
  EXPECT_THAT(ErrorOf("prediction: {tracker: {acceleration_noise: -1}}"),
              HasSubstr("s.yaml: prediction: "));
  EXPECT_THAT(ErrorOf("prediction: {tracker: {acceleration_noise: -1}}"),
              HasSubstr("acceleration_noise"));
  EXPECT_THAT(ErrorOf("prediction: {band: {sigmas: .nan}}"),
              HasSubstr("s.yaml: prediction.band.sigmas: "));
  EXPECT_THAT(ErrorOf("prediction: {gate: {cycles: 0}}"),
              HasSubstr("s.yaml: prediction.gate.cycles: must be a whole number in 1..100"));
  EXPECT_THAT(ErrorOf("prediction: {gate: {enterr: 3}}"), HasSubstr("prediction.gate.enterr"));
  EXPECT_THAT(ErrorOf("prediction: {tracker: 3}"), HasSubstr("prediction.tracker"));
  EXPECT_THAT(ErrorOf("prediction: [1]"), HasSubstr("s.yaml: prediction: expected a mapping"));
}

}  // namespace
}  // namespace ddp::twin
