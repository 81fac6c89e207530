#include "twin/episode/run_metrics.h"

#include <gtest/gtest.h>

namespace ddp::twin {
namespace {

TEST(RunMetrics, SummarizeUsesNearestRankPercentiles) {
  std::vector<double> samples;
  for (int i = 20; i >= 1; --i) samples.push_back(i);  // unsorted on purpose
  const TimingSummary s = Summarize(samples);
  EXPECT_DOUBLE_EQ(s.median, 10.0);  // rank ceil(0.5 · 20) = 10
  EXPECT_DOUBLE_EQ(s.p95, 19.0);     // rank ceil(0.95 · 20) = 19
  EXPECT_DOUBLE_EQ(s.max, 20.0);
  const TimingSummary one = Summarize({3.5});
  EXPECT_DOUBLE_EQ(one.median, 3.5);
  EXPECT_DOUBLE_EQ(one.p95, 3.5);
  const TimingSummary none = Summarize({});
  EXPECT_DOUBLE_EQ(none.median, 0.0);
  EXPECT_DOUBLE_EQ(none.max, 0.0);
}

// FORMATS.md §4: every field, absent optionals as null
TEST(RunMetrics, JsonCarriesEveryContractField) {
  RunMetrics m;
  m.scenario = "s";
  m.planner = "multi";
  m.truth = {{"ped", "crosses"}};
  m.min_clearance_m = 0.41;
  m.plan_ms = {1.2, 2.0, 3.1};
  m.cycles = 140;
  const nlohmann::json j = ToJson(m);
  for (const char* key : {"scenario", "planner", "truth", "collided", "first_collision_s",
                          "min_clearance_m", "reached_goal", "time_to_goal_s", "progress_m",
                          "min_speed_mps", "max_decel_mps2", "rms_jerk_mps3", "plan_ms", "cycles",
                          "fallbacks", "emergencies", "sim_time_s", "wall_time_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"at_fault_collided", "first_at_fault_collision_s", "at_fault_collisions",
                          "min_time_to_collision_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["first_collision_s"].is_null());
  EXPECT_TRUE(j["time_to_goal_s"].is_null());
  EXPECT_TRUE(j["first_at_fault_collision_s"].is_null());
  EXPECT_TRUE(j["min_time_to_collision_s"].is_null());  // no overlap within the horizon
  EXPECT_EQ(j["at_fault_collided"], false);
  EXPECT_EQ(j["at_fault_collisions"], 0);
  EXPECT_EQ(j["truth"]["ped"], "crosses");
  EXPECT_DOUBLE_EQ(j["plan_ms"]["p95"].get<double>(), 2.0);
  EXPECT_EQ(j["cycles"], 140);
  m.first_collision_s = 3.25;
  m.time_to_goal_s = 9.0;
  m.min_time_to_collision_s = 1.5;
  EXPECT_DOUBLE_EQ(ToJson(m)["min_time_to_collision_s"].get<double>(), 1.5);
  EXPECT_DOUBLE_EQ(ToJson(m)["first_collision_s"].get<double>(), 3.25);
  EXPECT_DOUBLE_EQ(ToJson(m)["time_to_goal_s"].get<double>(), 9.0);
}

// FORMATS.md §4: external_inputs only for a run given --localisation or --agents.
TEST(RunMetrics, ExternalInputsAppearOnlyWhenGiven) {
  RunMetrics m;
  EXPECT_FALSE(ToJson(m).contains("external_inputs"));
  InputCounters c;
  c.datagrams = 3;
  c.accepted = 2;
  c.Drop(DropReason::kUnknownId);
  m.external_inputs["agents"] = {"udp:127.0.0.1:5601", c};
  const nlohmann::json j = ToJson(m)["external_inputs"];
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j["agents"]["source"], "udp:127.0.0.1:5601");
  EXPECT_EQ(j["agents"]["accepted"], 2);
  EXPECT_EQ(j["agents"]["dropped"]["unknown_id"], 1);
}

}  // namespace
}  // namespace ddp::twin
