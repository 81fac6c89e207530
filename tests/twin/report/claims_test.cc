// The claims of `twin report` (twin/report/claims.h), computed from hand-made run metrics whose
// answers are known: each claim holds on a world that satisfies it, fails on one run that
// breaks it, and perturbed runs never count.

#include "twin/report/claims.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <vector>

namespace ddp::twin {
namespace {

struct Spec {
  std::string planner;
  std::string truth = "walks_on";  // walks_on (p 0.8, likely) or crosses (p 0.2)
  int seed = 0;
  std::optional<double> goal_s = 8.0;
  bool collided = false;
  double clearance = 0.4;
  double decel = 1.0;
  int emergencies = 0;
  std::optional<double> v_reveal = std::nullopt;
  PerturbationKind perturbation = PerturbationKind::kNone;
};

ReportRun Make(const Spec& s) {
  ReportRun r;
  r.metrics.scenario = "ped";
  r.metrics.planner = s.planner;
  r.metrics.truth = {{"ped", s.truth}};
  r.seed_index = s.seed;
  r.seed = 1 + s.seed;
  r.perturbation = {s.perturbation, s.perturbation == PerturbationKind::kNone ? 0.0 : 3.0};
  r.truth_probability = s.truth == "walks_on" ? 0.8 : 0.2;
  r.likely_truth = s.truth == "walks_on";
  r.a_min = -3.0;
  r.metrics.collided = s.collided;
  r.metrics.min_clearance_m = s.clearance;
  r.metrics.reached_goal = s.goal_s.has_value();
  r.metrics.time_to_goal_s = s.goal_s;
  r.metrics.max_brake_decel_mps2 = s.decel;
  r.metrics.emergencies = s.emergencies;
  // multi comes to rest under the unlikely truth (it needs a stop), nowhere else
  r.metrics.min_speed_mps = s.planner == "multi" && s.truth == "crosses" ? 0.0 : 1.0;
  if (s.v_reveal) {
    r.reveal_s = 4.3;
    r.speed_at_reveal_mps = s.v_reveal;
  }
  return r;
}

// Two truths × three seeds where every claim holds: multi 1 s sooner under the likely truth,
// 0.2 s slower under the unlikely one; most_likely collides when the unlikely truth plays.
std::vector<ReportRun> AllHold() {
  std::vector<ReportRun> runs;
  for (int seed = 0; seed < 3; ++seed) {
    const double jitter = 0.1 * seed;
    runs.push_back(Make({"multi", "walks_on", seed, 8.0 + jitter, false, 0.4, 1.0, 0, 2.0}));
    runs.push_back(Make({"most_likely", "walks_on", seed, 7.5, false, 0.3, 0.5, 0, 2.5}));
    runs.push_back(Make({"conservative", "walks_on", seed, 9.0, false, 0.6, 1.0, 0, 1.5}));
    runs.push_back(Make({"multi", "crosses", seed, 9.5, false, 0.3, 2.0, 0, 2.0 + jitter}));
    runs.push_back(Make({"most_likely", "crosses", seed, 9.0, true, 0.0, 6.0, 1, 2.5}));
    runs.push_back(Make({"conservative", "crosses", seed, 9.3, false, 0.5, 1.0, 0, 1.5}));
  }
  return runs;
}

const ClaimRow& Row(const ClaimsReport& r, const std::string& id) {
  for (const ClaimRow& row : r.claims) {
    if (row.id == id) return row;
  }
  ADD_FAILURE() << "no claim " << id;
  return r.claims.front();
}

TEST(Claims, EveryClaimHoldsWhereTheRunsSatisfyIt) {
  const ClaimsReport r = ComputeClaims(AllHold());
  for (const ClaimRow& row : r.claims) {
    if (row.id == "O4") continue;  // multi is 0.2 s slower under the unlikely truth here
    EXPECT_EQ(row.verdict, Verdict::kHolds) << row.id << ": " << row.why;
  }
  EXPECT_EQ(Row(r, "O4").verdict, Verdict::kFails);
  EXPECT_EQ(Row(r, "P1").n, 6u);
  EXPECT_EQ(Row(r, "P1").rates[0].rate.count, 0u);
  EXPECT_EQ(Row(r, "P2").n, 6u);
  // P4: gains 1.0, 0.9, 0.8 under the likely truth
  const MeanEstimate likely = Row(r, "P4").means[0].mean;
  EXPECT_EQ(likely.n, 3u);
  EXPECT_NEAR(likely.mean, 0.9, 1e-12);
  EXPECT_GT(likely.lo, 0.0);
  // P5: per seed 0.8·(1.0 − 0.1·seed) + 0.2·(−0.2)
  const MeanEstimate weighted = Row(r, "P5").means[0].mean;
  EXPECT_EQ(weighted.n, 3u);
  EXPECT_NEAR(weighted.mean, 0.8 * 0.9 - 0.04, 1e-12);
  // P6: three unlikely most_likely runs, all collided
  EXPECT_EQ(Row(r, "P6").n, 3u);
  EXPECT_EQ(Row(r, "P6").rates[0].rate.count, 3u);
  // P7: 0.5 m/s over conservative under walks_on, 0.5 + 0.1·seed under crosses
  EXPECT_EQ(Row(r, "P7").n, 6u);
  EXPECT_NEAR(Row(r, "P7").means[0].mean.mean, 0.55, 1e-12);
  EXPECT_NEAR(Row(r, "P7").means[1].mean.mean, 0.45, 1e-12);
}

TEST(Claims, TheTimeTableHasEachTruthAndTheWeightedRow) {
  const ClaimsReport r = ComputeClaims(AllHold());
  ASSERT_EQ(r.times.size(), 3u);
  EXPECT_EQ(r.times[0].truth, "ped=walks_on");
  EXPECT_TRUE(r.times[0].likely);
  EXPECT_NEAR(r.times[0].multi_s.mean, 8.1, 1e-12);
  EXPECT_NEAR(r.times[0].conservative_s.mean, 9.0, 1e-12);
  EXPECT_NEAR(r.times[0].gain_percent, 10.0, 1e-9);
  EXPECT_EQ(r.times[1].truth, "ped=crosses");
  EXPECT_NEAR(r.times[1].gain_s.mean, -0.2, 1e-12);
  EXPECT_EQ(r.times[2].truth, "weighted");
  EXPECT_NEAR(r.times[2].multi_s.mean, 0.8 * 8.1 + 0.2 * 9.5, 1e-12);
  ASSERT_EQ(r.reveals.size(), 2u);
  EXPECT_NEAR(r.reveals[0].conservative_mps.mean, 1.5, 1e-12);
}

TEST(Claims, OneCollisionOfMultiFailsTheFirstTwoClaims) {
  std::vector<ReportRun> runs = AllHold();
  runs[3].metrics.collided = true;  // multi, crosses, seed 0
  runs[3].metrics.min_clearance_m = 0.0;
  const ClaimsReport r = ComputeClaims(runs);
  EXPECT_EQ(Row(r, "P1").verdict, Verdict::kFails);
  EXPECT_EQ(Row(r, "P1").rates[0].rate.count, 1u);
  EXPECT_EQ(Row(r, "P1").why, "1 of 6 runs collided");
  EXPECT_EQ(Row(r, "P2").verdict, Verdict::kFails);
  EXPECT_EQ(Row(r, "P2").rates[0].rate.count, 1u);
  EXPECT_EQ(Row(r, "O3").verdict, Verdict::kFails);
}

TEST(Claims, ComingCloserIsLessSafeOnlyBelowTheFloor) {
  std::vector<ReportRun> runs = AllHold();
  runs[0].metrics.min_clearance_m = 0.2;  // closer than conservative's 0.6, above the 0.05 m floor
  EXPECT_EQ(Row(ComputeClaims(runs), "P2").verdict, Verdict::kHolds);
  runs[0].metrics.min_clearance_m = 0.03;
  const ClaimsReport r = ComputeClaims(runs);
  EXPECT_EQ(Row(r, "P2").verdict, Verdict::kFails);
  EXPECT_EQ(Row(r, "P2").rates[1].rate.count, 1u);
  // a conservative run that came even closer makes multi's 0.03 m not less safe
  runs[2].metrics.min_clearance_m = 0.02;
  EXPECT_EQ(Row(ComputeClaims(runs), "P2").verdict, Verdict::kHolds);
}

TEST(Claims, MissingTheGoalWhereConservativeReachesItFails) {
  std::vector<ReportRun> runs = AllHold();
  runs[0].metrics.reached_goal = false;
  runs[0].metrics.time_to_goal_s.reset();
  const ClaimsReport r = ComputeClaims(runs);
  EXPECT_EQ(Row(r, "P3").verdict, Verdict::kFails);
  EXPECT_EQ(Row(r, "P3").n, 6u);
  // the weighted row drops the seed that lost a pair; the likely row has two pairs left
  EXPECT_EQ(r.times[0].pairs, 2u);
  EXPECT_EQ(r.times[2].pairs, 2u);
}

TEST(Claims, SlowerUnderTheLikelyTruthFailsTheSoonerClaims) {
  std::vector<ReportRun> runs = AllHold();
  for (ReportRun& run : runs) {
    if (run.metrics.planner == "multi" && run.likely_truth) run.metrics.time_to_goal_s = 9.2;
  }
  const ClaimsReport r = ComputeClaims(runs);
  EXPECT_EQ(Row(r, "P4").verdict, Verdict::kFails);
  EXPECT_EQ(Row(r, "P5").verdict, Verdict::kFails);
}

TEST(Claims, MostLikelyMustCollideOrBrakeAtItsLimit) {
  std::vector<ReportRun> runs = AllHold();
  runs[4].metrics.collided = false;  // most_likely, crosses, seed 0: stopped at 2.8 of 3 m/s²
  runs[4].metrics.max_brake_decel_mps2 = 2.8;
  ClaimsReport r = ComputeClaims(runs);
  EXPECT_EQ(Row(r, "P6").verdict, Verdict::kHolds);
  EXPECT_EQ(Row(r, "P6").rates[1].rate.count, 1u);
  runs[4].metrics.max_brake_decel_mps2 =
      2.0;  // below 80 % of |a_min|: it did not have to brake hard
  r = ComputeClaims(runs);
  EXPECT_EQ(Row(r, "P6").verdict, Verdict::kFails);
  EXPECT_EQ(Row(r, "P6").why, "2 of 3 runs collided or braked at the limit");
}

// An unlikely truth under which multi never stops asks nothing of most_likely: not counted.
TEST(Claims, OnlyUnlikelyTruthsThatNeedAStopCount) {
  std::vector<ReportRun> runs = AllHold();
  runs[4].metrics.collided = false;  // most_likely, crosses, seed 0: did not brake hard ...
  runs[4].metrics.max_brake_decel_mps2 = 0.5;
  runs[3].metrics.min_speed_mps = 1.2;  // ... and multi, same seed, never stopped: nothing to pay
  const ClaimsReport r = ComputeClaims(runs);
  EXPECT_EQ(Row(r, "P6").n, 2u);
  EXPECT_EQ(Row(r, "P6").verdict, Verdict::kHolds);
}

TEST(Claims, DelayedBrakingNeedsMultiBetweenTheOthers) {
  std::vector<ReportRun> runs = AllHold();
  for (ReportRun& run : runs) {
    if (run.metrics.planner == "multi") run.speed_at_reveal_mps = 1.5;  // braked like conservative
  }
  const ClaimsReport r = ComputeClaims(runs);
  EXPECT_EQ(Row(r, "P7").verdict, Verdict::kFails);
  EXPECT_EQ(Row(r, "P7").rates[0].rate.count, 0u);
}

TEST(Claims, AMeanOfOneSampleDecidesNothing) {
  std::vector<ReportRun> one_seed;
  for (const ReportRun& run : AllHold()) {
    if (run.seed_index == 0) one_seed.push_back(run);
  }
  const ClaimsReport r = ComputeClaims(one_seed);
  EXPECT_EQ(Row(r, "P4").verdict, Verdict::kNoData);
  EXPECT_EQ(Row(r, "O4").verdict, Verdict::kNoData);
  EXPECT_NE(Row(r, "P4").why.find("fewer than 2 samples"), std::string::npos);
  EXPECT_EQ(Row(r, "P7").verdict, Verdict::kHolds);  // two truths: two triples
  EXPECT_EQ(Row(r, "P1").verdict, Verdict::kHolds);  // counts need no interval
}

TEST(Claims, PerturbedRunsAndMissingPlannersDoNotCount) {
  std::vector<ReportRun> runs = AllHold();
  Spec bad{"multi", "walks_on", 0, std::nullopt, true, 0.0};
  bad.perturbation = PerturbationKind::kNoise;
  runs.push_back(Make(bad));
  EXPECT_EQ(Row(ComputeClaims(runs), "P1").verdict, Verdict::kHolds);
  // no conservative runs: the paired claims have no data
  std::vector<ReportRun> no_cons;
  for (const ReportRun& run : AllHold()) {
    if (run.metrics.planner != "conservative") no_cons.push_back(run);
  }
  const ClaimsReport r = ComputeClaims(no_cons);
  EXPECT_EQ(Row(r, "P2").verdict, Verdict::kNoData);
  EXPECT_EQ(Row(r, "P4").verdict, Verdict::kNoData);
  EXPECT_EQ(Row(r, "O1").verdict, Verdict::kNoData);
  EXPECT_EQ(Row(ComputeClaims({}), "P1").verdict, Verdict::kNoData);
}

}  // namespace
}  // namespace ddp::twin
