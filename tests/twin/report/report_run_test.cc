// A report run as runs.json holds it (twin/report/report_run.h): the §4 metrics with a
// "report" object, read back to the same run, field for field.

#include "twin/report/report_run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ddp::twin {
namespace {

// Every field set, none at its default.
ReportRun Full() {
  ReportRun r;
  RunMetrics& m = r.metrics;
  m.scenario = "ped";
  m.planner = "most_likely";
  m.truth = {{"car", "turns"}, {"ped", "crosses"}};
  m.collided = true;
  m.first_collision_s = 4.25;
  m.min_clearance_m = 0.0;
  m.reached_goal = false;
  m.progress_m = 7.5;
  m.min_speed_mps = -1.9e-6;
  m.max_decel_mps2 = 9.1;
  m.rms_jerk_mps3 = 1.2;
  m.plan_ms = {0.08, 0.13, 0.29};
  m.cycles = 142;
  m.fallbacks = 2;
  m.emergencies = 1;
  m.sim_time_s = 14.1;
  m.wall_time_s = 0.12;
  m.solver = "tree_ipm";
  m.seed = 18446744073709551615ULL;  // the largest seed survives (no double on the way)
  m.min_decision_time_s = 1.1;
  m.bridge = "pty";
  m.estimate = "odometry";
  m.link_lost = "no answer";
  m.max_brake_decel_mps2 = 2.9;
  m.margins_m = {{"car", 0.1}, {"ped", 0.15}};
  m.at_fault_collided = true;
  m.first_at_fault_collision_s = 4.5;
  m.at_fault_collisions = 2;
  m.min_time_to_collision_s = 0.0;
  r.seed_index = 3;
  r.seed = 45;
  r.perturbation = {PerturbationKind::kShift, -0.5};
  r.truth_probability = 0.2;
  r.likely_truth = false;
  r.a_min = -3.0;
  r.reveal_s = 4.3;
  r.speed_at_reveal_mps = 1.25;
  return r;
}

TEST(ReportRun, RunsJsonIsTheMetricsWithAReportObject) {
  const nlohmann::json j = ToJson(Full());
  nlohmann::json metrics = j;
  metrics.erase("report");
  EXPECT_EQ(metrics, ToJson(Full().metrics));
  const nlohmann::json& r = j.at("report");
  EXPECT_EQ(r.at("perturbation"), "shift");
  EXPECT_EQ(r.at("level"), -0.5);
  EXPECT_EQ(r.at("seed_index"), 3);
  EXPECT_EQ(r.at("seed"), 45);
  EXPECT_EQ(r.at("reveal_s"), 4.3);
  EXPECT_EQ(r.size(), 9U);
}

TEST(ReportRun, ReadsBackFieldForField) {
  const ReportRun back = ReportRunFromJson(nlohmann::json::parse(ToJson(Full()).dump()));
  EXPECT_EQ(ToJson(back), ToJson(Full()));
  EXPECT_EQ(back.metrics.seed, Full().metrics.seed);
  EXPECT_EQ(back.perturbation, Full().perturbation);
  EXPECT_EQ(back.metrics.link_lost, "no answer");
  EXPECT_EQ(back.metrics.at_fault_collisions, 2);
  EXPECT_EQ(back.metrics.min_time_to_collision_s, 0.0);
  EXPECT_DOUBLE_EQ(back.metrics.min_speed_mps, -1.9e-6);
}

TEST(ReportRun, AbsentValuesAndNonFiniteNumbersReadBack) {
  ReportRun r = Full();
  r.metrics.first_collision_s.reset();
  r.metrics.first_at_fault_collision_s.reset();
  r.metrics.min_time_to_collision_s.reset();
  r.metrics.seed.reset();
  r.metrics.link_lost.reset();
  r.metrics.min_clearance_m = std::numeric_limits<double>::infinity();  // no agent
  r.metrics.rms_jerk_mps3 = std::numeric_limits<double>::quiet_NaN();
  r.reveal_s.reset();
  r.speed_at_reveal_mps.reset();
  const nlohmann::json j = nlohmann::json::parse(ToJson(r).dump());
  EXPECT_TRUE(j.at("min_clearance_m").is_null());  // JSON has no infinity
  const ReportRun back = ReportRunFromJson(j);
  EXPECT_TRUE(std::isinf(back.metrics.min_clearance_m));
  EXPECT_TRUE(std::isnan(back.metrics.rms_jerk_mps3));
  EXPECT_FALSE(back.metrics.first_collision_s);
  EXPECT_FALSE(back.metrics.first_at_fault_collision_s);
  EXPECT_FALSE(back.metrics.min_time_to_collision_s);
  EXPECT_FALSE(back.metrics.seed);
  EXPECT_FALSE(back.metrics.link_lost);
  EXPECT_FALSE(back.reveal_s);
  EXPECT_EQ(ToJson(back).dump(), ToJson(r).dump());
}

TEST(ReportRun, AMissingFieldOrAnUnknownPerturbationIsNamed) {
  nlohmann::json j = ToJson(Full());
  j.erase("cycles");
  try {
    ReportRunFromJson(j);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "run: missing field cycles");
  }
  j = ToJson(Full());
  j["report"].erase("a_min");
  EXPECT_THROW(ReportRunFromJson(j), std::invalid_argument);
  j = ToJson(Full());
  j["report"]["perturbation"] = "wind";
  EXPECT_THROW(ReportRunFromJson(j), std::invalid_argument);
}

TEST(ReportRun, ByNamesItsPlanner) {
  EXPECT_TRUE(Full().By(planner::PlannerKind::kMostLikely));
  EXPECT_FALSE(Full().By(planner::PlannerKind::kMulti));
}

}  // namespace
}  // namespace ddp::twin
