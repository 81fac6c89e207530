#include "planner/decide/failsafe.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "planner/cells/trajectory_sides.h"
#include "planner/decide/fallback_plans.h"
#include "planner/decide/speed_planner.h"

namespace ddp::planner {
namespace {

const Horizon kHorizon{0.1, 50};
const Limits kLimits{3.0, -3.0, 1.5, -10.0, 10.0};

// a constant-speed branch from s = 0: s_k = v·k·dt, a = j = 0
BranchTrajectory Cruise(double v) {
  const int n = kHorizon.steps;
  BranchTrajectory b = BranchTrajectory::Starting({0.0, v, 0.0}, n);
  b.s = Eigen::VectorXd::LinSpaced(n + 1, 0.0, v * n * kHorizon.dt);
  b.v.setConstant(v);
  return b;
}

// the dense-time check the planner plans with, as ClassifySides reads it: no obstacle met
bool MeetsNone(const BranchTrajectory& b, const std::vector<StObstacle>& set) {
  const std::vector<Side> sides = ClassifySides(b, Future{"all", 1.0, set}, kHorizon, kLimits);
  return std::find(sides.begin(), sides.end(), Side::kNone) == sides.end();
}

TEST(StopFrom, FollowsTheBranchThenBrakesToRestAndStays) {
  const BranchTrajectory cruise = Cruise(2.0);
  const BranchTrajectory stop = StopFrom(cruise, 5, kHorizon, kLimits);
  for (int k = 0; k <= 5; ++k) EXPECT_EQ(stop.s[k], cruise.s[k]);
  EXPECT_EQ(stop.v[kHorizon.steps], 0.0);
  EXPECT_EQ(stop.a[kHorizon.steps], 0.0);
  for (int k = 5; k < kHorizon.steps; ++k) {
    EXPECT_GE(stop.j[k], kLimits.j_min - 1e-9);
    EXPECT_LE(stop.j[k], kLimits.j_max + 1e-9);
    EXPECT_GE(stop.a[k + 1], kLimits.a_min - 1e-9);
    EXPECT_LE(stop.s[k], stop.s[k + 1] + 1e-12);
  }
  EXPECT_EQ(StopFrom(cruise, kHorizon.steps, kHorizon, kLimits).s, cruise.s);
}

TEST(OccupancySet, ReadsTrajectoriesAsClassifySidesDoes) {
  // a zone at 3..4 m blocked from 1 s to the end: a stop from 2 m/s at step 1 ends near 1.1 m
  const std::vector<StObstacle> set{StObstacle::Rectangle("zone", 1.0, 5.0, 3.0, 4.0)};
  const OccupancySet occupancy(set, kHorizon, kLimits);
  const BranchTrajectory stop = StopFrom(Cruise(2.0), 1, kHorizon, kLimits);
  EXPECT_TRUE(occupancy.Avoids(stop));
  EXPECT_TRUE(MeetsNone(stop, set));
  EXPECT_FALSE(occupancy.Avoids(Cruise(2.0)));  // drives into the zone at 1.5 s
  EXPECT_FALSE(MeetsNone(Cruise(2.0), set));
}

TEST(FindFailsafe, FinishesAPassItIsCommittedToRatherThanStopInThePath) {
  // a zone at 1.0..1.6 m from 0 s to 0.9 s, and again from 2 s on: at 2 m/s a stop from step 1
  // ends inside it (before 2 s it is free, after 2 s the car stands in it); going on past
  // 1.6 m by 0.9 s is too late (1.8 m at 0.9 s: just past), so the stop must come after it
  const std::vector<StObstacle> set{StObstacle::Rectangle("late", 2.0, 5.0, 1.0, 1.6)};
  const OccupancySet occupancy(set, kHorizon, kLimits);
  Plan plan;
  plan.horizon = kHorizon;
  plan.status = PlanStatus::kOk;
  plan.branches.push_back({});
  plan.branches[0].trajectory = Cruise(2.0);
  const std::optional<Failsafe> fs = FindFailsafe(plan, 0, 1, occupancy, kLimits);
  ASSERT_TRUE(fs);
  EXPECT_GT(fs->stop_step, 1);
  EXPECT_TRUE(MeetsNone(fs->trajectory, set));
  EXPECT_GE(fs->trajectory.s[kHorizon.steps], 1.6 - 1e-4);  // stopped beyond the zone
  // the earliest such stop: one step sooner would end in the zone
  EXPECT_FALSE(occupancy.Avoids(
      StopFrom(plan.branches[0].trajectory, fs->stop_step - 1, kHorizon, kLimits)));
  // a zone the car can neither stop before nor pass: none
  const std::vector<StObstacle> wall{StObstacle::Rectangle("wall", 0.0, 5.0, 0.5, 100.0)};
  EXPECT_FALSE(FindFailsafe(plan, 0, 1, OccupancySet(wall, kHorizon, kLimits), kLimits));
}

// --- the property: random problems, the union of their futures as the set ---

std::vector<StObstacle> RandomObstacles(std::mt19937& rng, const std::string& prefix) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<StObstacle> out;
  const int k = static_cast<int>(u(rng) * 3);
  for (int o = 0; o < k; ++o) {
    const double t0 = u(rng) * 4, s0 = 0.5 + u(rng) * 12;
    const std::string name = prefix + std::to_string(o);
    if (u(rng) < 0.5) {
      out.push_back(StObstacle::Rectangle(name, t0, t0 + 0.1 + u(rng) * 3, s0, s0 + 0.3 + u(rng)));
    } else {
      // a band moving along the path, off the step grid
      StObstacle band{name, {}};
      const double v = 2 * u(rng) - 0.5, len = 0.3 + u(rng);
      for (double t = t0; t < t0 + 2.5; t += 0.13 + 0.5 * u(rng)) {
        band.samples.push_back({t, s0 + v * (t - t0), s0 + v * (t - t0) + len});
      }
      if (band.samples.size() < 2) band.samples.push_back({t0 + 2.6, s0, s0 + len});
      out.push_back(std::move(band));
    }
  }
  return out;
}

TEST(FailsafeProperty, EveryOkPlansStopFromTheCommittedStateAvoidsTheUnion) {
  std::mt19937 rng(1919);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int verified = 0, previous = 0, brake = 0, none = 0;
  for (int c = 0; c < 150; ++c) {
    PlanningProblem p;
    p.horizon = kHorizon;
    p.limits = kLimits;
    p.ego = {5.0 * u(rng), 0.3 + 2.5 * u(rng), -1.0 + 2.0 * u(rng)};
    p.planner = c % 3 == 0 ? PlannerKind::kMostLikely : PlannerKind::kMulti;
    p.decision.mode = DecisionConfig::Mode::kSearch;
    p.decision.reveal_time = 0.3 + 2 * u(rng);
    FailsafeRequest request;
    const int m = 1 + static_cast<int>(u(rng) * 3);
    for (int i = 0; i < m; ++i) {
      Future f{"f" + std::to_string(i), 1.0 / m, RandomObstacles(rng, "f" + std::to_string(i))};
      for (StObstacle& o : f.obstacles) {
        for (BandSample& s : o.samples) {
          s.s_lo += p.ego.s;  // on the path, ahead of the ego
          s.s_hi += p.ego.s;
        }
      }
      request.occupancy.insert(request.occupancy.end(), f.obstacles.begin(), f.obstacles.end());
      p.futures.push_back(std::move(f));
    }
    // an agent no future expects (a catch-all's occupancy): only the fail-safe knows it
    const std::vector<StObstacle> extra = RandomObstacles(rng, "x");
    for (StObstacle o : extra) {
      for (BandSample& s : o.samples) {
        s.s_lo += p.ego.s;
        s.s_hi += p.ego.s;
      }
      request.occupancy.push_back(std::move(o));
    }
    SpeedPlanner planner;
    const Plan plan = planner.MakePlan(p, request);
    const std::string& fs = plan.stats.failsafe;
    ASSERT_FALSE(fs.empty()) << "case " << c;
    if (plan.status != PlanStatus::kOk || plan.stats.rest_wait) {
      previous += fs == "previous";
      brake += fs == "brake";
      if (fs == "brake") {
        EXPECT_TRUE(MeetsNone(plan.branches[0].trajectory, request.occupancy));
      }
      continue;
    }
    if (fs == "none") {
      // an ok plan kept only when braking now meets the set too
      ++none;
      EXPECT_FALSE(MeetsNone(EmergencyStop(p.ego, kHorizon, kLimits), request.occupancy))
          << "case " << c;
      continue;
    }
    ASSERT_EQ(fs, "verified") << "case " << c;
    ++verified;
    const BranchTrajectory& followed = plan.branches[BranchToFollow(plan)].trajectory;
    const BranchTrajectory& via = plan.branches[plan.stats.failsafe_branch].trajectory;
    const BranchTrajectory stop = StopFrom(via, plan.stats.failsafe_step, kHorizon, kLimits);
    // it branches off no earlier than the committed step, from the followed branch's state
    EXPECT_GE(plan.stats.failsafe_step, 1);
    for (int k = 0; k <= 1; ++k) EXPECT_NEAR(stop.s[k], followed.s[k], 1e-9) << "case " << c;
    // a stop: jerk-limited, at rest at the end, and out of every obstacle in continuous time
    EXPECT_EQ(stop.v[kHorizon.steps], 0.0) << "case " << c;
    for (int k = plan.stats.failsafe_step; k < kHorizon.steps; ++k) {
      ASSERT_GE(stop.j[k], kLimits.j_min - 1e-9) << "case " << c;
      ASSERT_LE(stop.j[k], kLimits.j_max + 1e-9) << "case " << c;
    }
    EXPECT_TRUE(MeetsNone(stop, request.occupancy)) << "case " << c;
  }
  // the property is not vacuous, and the other outcomes happen too
  EXPECT_GT(verified, 60);
  EXPECT_GT(brake + previous + none, 0);
}

// A plan without a stop gives way to the last verified one, advanced one step
TEST(FailsafeProperty, APlanWithoutAStopDrivesTheLastVerifiedOne) {
  PlanningProblem p;
  p.horizon = kHorizon;
  p.limits = kLimits;
  p.ego = {0.0, 2.0, 0.0};
  p.futures.push_back({"free", 1.0, {}});
  SpeedPlanner planner;
  FailsafeRequest request;
  const Plan first = planner.MakePlan(p, request);
  ASSERT_EQ(first.stats.failsafe, "verified");
  // then a wall appears just beyond where that stop ends: a stop from the new plan's step 1
  // (one step later) cannot avoid it; the last verified stop, one step on, is driven
  const BranchTrajectory kept =
      StopFrom(first.branches[0].trajectory, first.stats.failsafe_step, kHorizon, kLimits);
  const double s_rest = kept.s[kHorizon.steps];
  request.occupancy = {StObstacle::Rectangle("wall", 0.0, 5.0, s_rest + 0.01, 100.0)};
  PlanningProblem next = p;
  next.ego = first.branches[0].trajectory.At(1);
  const Plan second = planner.MakePlan(next, request);
  EXPECT_EQ(second.stats.failsafe, "previous");
  EXPECT_EQ(second.status, PlanStatus::kFallback);
  EXPECT_NEAR(second.branches[0].trajectory.s[0], kept.s[1], 1e-12);
  EXPECT_NEAR(second.branches[0].trajectory.s[kHorizon.steps], s_rest, 1e-9);
  EXPECT_TRUE(MeetsNone(second.branches[0].trajectory, request.occupancy));
}

}  // namespace
}  // namespace ddp::planner
