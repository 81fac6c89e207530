// The robustness table (twin/report/robustness.h) from hand-made runs: one row per
// perturbation (kind and level, first appearance first) and planner (kAllPlanners' order),
// each counting its own runs only.

#include "twin/report/robustness.h"

#include <gtest/gtest.h>

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace ddp::twin {
namespace {

using planner::PlannerKind;
constexpr double kNoAgent = std::numeric_limits<double>::infinity();

struct Spec {
  PlannerKind planner;
  Perturbation perturbation;
  bool collided = false;
  int emergencies = 0;
  int fallbacks = 0;
  bool goal = true;
  double clearance = 0.5;
  bool at_fault = false;
  std::optional<double> ttc = std::nullopt;
};

ReportRun Make(const Spec& s) {
  ReportRun r;
  r.metrics.scenario = "ped";
  r.metrics.planner = planner::ToString(s.planner);
  r.metrics.truth = {{"ped", "crosses"}};
  r.perturbation = s.perturbation;
  r.metrics.collided = s.collided;
  r.metrics.at_fault_collided = s.at_fault;
  r.metrics.emergencies = s.emergencies;
  r.metrics.fallbacks = s.fallbacks;
  r.metrics.reached_goal = s.goal;
  r.metrics.min_clearance_m = s.clearance;
  r.metrics.min_time_to_collision_s = s.ttc;
  return r;
}

const Perturbation kNone{};
const Perturbation kNoise3{PerturbationKind::kNoise, 3.0};
const Perturbation kNoise2{PerturbationKind::kNoise, 2.0};

std::vector<ReportRun> Runs() {
  return {
      Make({PlannerKind::kMulti, kNone, false, 0, 1, true, 0.2, false, 1.5}),
      Make({PlannerKind::kConservative, kNoise3, false, 0, 0, true, 0.6}),
      Make({PlannerKind::kConservative, kNone, false, 0, 0, true, kNoAgent}),
      Make({PlannerKind::kMulti, kNone, false, 0, 0, false, 0.4, false, 0.7}),
      Make({PlannerKind::kMostLikely, kNone, true, 2, 0, false, 0.0, true}),
      Make({PlannerKind::kConservative, kNone, false, 0, 0, true, kNoAgent}),
      Make({PlannerKind::kMulti, kNoise3, true, 1, 3, true, 0.0, false}),  // not its fault
      Make({PlannerKind::kMulti, kNoise2, false, 0, 0, true, 0.3}),
  };
}

TEST(Robustness, RowsPerPerturbationInFirstAppearanceThenPlannerOrder) {
  const std::vector<RobustnessRow> rows = ComputeRobustness(Runs());
  ASSERT_EQ(rows.size(), 6U);
  // none appears first (run 0), then noise × 3 (run 1), then noise × 2 (run 7)
  const Perturbation order[] = {kNone, kNone, kNone, kNoise3, kNoise3, kNoise2};
  const PlannerKind planners[] = {PlannerKind::kMulti,        PlannerKind::kMostLikely,
                                  PlannerKind::kConservative, PlannerKind::kMulti,
                                  PlannerKind::kConservative, PlannerKind::kMulti};
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(rows[i].perturbation, order[i]) << i;
    EXPECT_EQ(rows[i].planner, planners[i]) << i;
  }
}

TEST(Robustness, CountsAndClearanceOfEachRow) {
  const std::vector<RobustnessRow> rows = ComputeRobustness(Runs());
  ASSERT_EQ(rows.size(), 6U);
  const RobustnessRow& multi = rows[0];  // none: runs 0 and 3
  EXPECT_EQ(multi.collisions.n, 2U);
  EXPECT_EQ(multi.collisions.count, 0U);
  EXPECT_EQ(multi.at_fault.count, 0U);
  EXPECT_EQ(multi.emergencies.count, 0U);
  EXPECT_EQ(multi.fallbacks.count, 1U);  // runs with at least one fallback
  EXPECT_EQ(multi.goal.count, 1U);
  EXPECT_EQ(multi.min_clearance_m.n, 2U);
  EXPECT_DOUBLE_EQ(multi.min_clearance_m.mean, 0.3);
  EXPECT_NEAR(multi.min_clearance_m.lo, 0.3 - 12.7062 * 0.1, 1e-9);  // t(1) · s / √2, s = 0.1√2
  EXPECT_EQ(multi.min_ttc_s, 0.7);  // the lower of its two runs' minima
  EXPECT_EQ(multi.with_ttc.count, 2U);

  const RobustnessRow& most_likely = rows[1];
  EXPECT_EQ(most_likely.collisions.count, 1U);
  EXPECT_EQ(most_likely.collisions.n, 1U);
  EXPECT_EQ(most_likely.at_fault.count, 1U);
  EXPECT_EQ(most_likely.at_fault.n, 1U);
  EXPECT_EQ(most_likely.emergencies.count, 1U);  // two stops in one run: one run
  EXPECT_EQ(most_likely.goal.count, 0U);

  const RobustnessRow& conservative = rows[2];  // no agent: no clearance to average
  EXPECT_EQ(conservative.collisions.n, 2U);
  EXPECT_EQ(conservative.min_clearance_m.n, 0U);
  EXPECT_FALSE(conservative.min_ttc_s.has_value());  // no run came within the horizon
  EXPECT_EQ(conservative.with_ttc.count, 0U);

  const RobustnessRow& noisy = rows[3];  // noise × 3, multi: run 6 only
  EXPECT_EQ(noisy.collisions.n, 1U);
  EXPECT_EQ(noisy.collisions.count, 1U);
  EXPECT_EQ(noisy.at_fault.count, 0U);  // rear-ended or while stopped
  EXPECT_EQ(noisy.emergencies.count, 1U);
  EXPECT_EQ(noisy.fallbacks.count, 1U);
  EXPECT_DOUBLE_EQ(noisy.min_clearance_m.mean, 0.0);
  EXPECT_EQ(rows[5].collisions.n, 1U);  // noise × 2 is a row of its own
  EXPECT_DOUBLE_EQ(rows[5].min_clearance_m.mean, 0.3);
}

TEST(Robustness, NoRunsNoRowsAndUnknownPlannersAreLeftOut) {
  EXPECT_TRUE(ComputeRobustness({}).empty());
  ReportRun other = Make({PlannerKind::kMulti, kNone});
  other.metrics.planner = "other";
  EXPECT_TRUE(ComputeRobustness({other}).empty());
}

}  // namespace
}  // namespace ddp::twin
