#include "planner/decide/speed_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <string>
#include <utility>

#include "planner/io/plan_json.h"
#include "planner/io/problem_json.h"
#include "tests/planner/plan_checker.h"

namespace ddp::planner {
namespace {

using nlohmann::json;

json Base(double v0, int steps = 50) {
  return json{
      {"dt", 0.1},
      {"steps", steps},
      {"ego", {{"s", 0.0}, {"v", v0}, {"a", 0.0}}},
      {"limits",
       {{"v_max", 3.0}, {"a_min", -3.0}, {"a_max", 2.0}, {"j_min", -10.0}, {"j_max", 10.0}}},
      {"weights", {{"v_ref", 3.0}, {"w_v", 1.0}, {"w_a", 1.0}, {"w_j", 0.1}, {"w_s", 0.1}}}};
}

json Rect(const std::string& agent, double t0, double t1, double s_lo, double s_hi) {
  return json{{"agent", agent}, {"t0", t0}, {"t1", t1}, {"s_lo", s_lo}, {"s_hi", s_hi}};
}

json Solve(const json& problem, PlannerOptions opts = {}) {
  SpeedPlanner planner(std::move(opts));
  return PlanToJson(planner.MakePlan(ProblemFromJson(problem)));
}

void ExpectValid(const json& problem, const json& plan) {
  const auto errors = testing::CheckPlan(problem, plan);
  for (const std::string& e : errors) ADD_FAILURE() << e;
}

double MinOver(const json& v, int from, int to) {
  double m = 1e300;
  for (int k = from; k <= to; ++k) m = std::min(m, v[k].get<double>());
  return m;
}

// Appendix "Example in ST graphs": no single trajectory serves both futures (future A forces
// the ego to yield at s ≤ 3 over 2.5–5 s, future B to be past 4.5 m over 3–5 s), yet delaying
// the decision to the reveal serves both.
json TwoFutureProblem() {
  json p = Base(1.5);
  p["futures"] =
      json::array({json{{"name", "A"},
                        {"probability", 0.6},
                        {"obstacles", json::array({Rect("red", 2.5, 5.0, 3.0, 12.0)})}},
                   json{{"name", "B"},
                        {"probability", 0.4},
                        {"obstacles", json::array({Rect("blue", 3.0, 5.0, -1.0, 4.5)})}}});
  p["decision"] = {{"mode", "search"}, {"reveal_time", 1.0}};
  return p;
}

TEST(SpeedPlannerTest, TwoFuturesNoSingleTrajectoryButADelayedDecisionServesBoth) {
  json p = TwoFutureProblem();
  p["planner"] = "conservative";
  const json conservative = Solve(p);
  EXPECT_EQ(conservative["status"], "emergency");  // no one trajectory satisfies both

  p["planner"] = "multi";
  const json plan = Solve(p);
  ASSERT_EQ(plan["status"], "ok");
  ExpectValid(p, plan);
  EXPECT_EQ(plan["decision_step"], 10);  // locked until the reveal at 1.0 s
  EXPECT_EQ(plan["branches"][0]["decisions"][0], "after");
  EXPECT_EQ(plan["branches"][1]["decisions"][0], "before");
  // they do split after the decision
  EXPECT_GT(plan["branches"][1]["s"][30].get<double>(),
            plan["branches"][0]["s"][30].get<double>() + 1.0);
}

TEST(SpeedPlannerTest, SearchFindsTheLongestFeasibleTrunkWhenTheRevealIsLate) {
  json p = TwoFutureProblem();
  p["decision"] = {{"mode", "search"}, {"reveal_time", 5.0}};
  const json plan = Solve(p);
  ASSERT_EQ(plan["status"], "ok");
  ExpectValid(p, plan);
  const int d = plan["decision_step"];
  EXPECT_GT(d, 10);
  EXPECT_LT(d, 30);  // the futures' corridors separate before 3 s
  // exact: one more locked step is infeasible
  p["decision"] = {{"mode", "fixed"}, {"t_d", (d + 1) * 0.1}};
  EXPECT_NE(Solve(p)["status"], "ok");
  p["decision"] = {{"mode", "fixed"}, {"t_d", d * 0.1}};
  EXPECT_EQ(Solve(p)["status"], "ok");
}

// The search's second pass runs up to the step before the reveal: with the reveal one step
// past the longest feasible trunk, that trunk (d_reveal − 1) is the answer, not one shorter.
TEST(SpeedPlannerTest, SearchReachesTheStepJustBeforeAnInfeasibleReveal) {
  json p = TwoFutureProblem();
  p["decision"] = {{"mode", "search"}, {"reveal_time", 5.0}};
  const int d = Solve(p)["decision_step"];
  ASSERT_GT(d, 10);
  p["decision"] = {{"mode", "search"}, {"reveal_time", (d + 1) * 0.1}};
  const json plan = Solve(p);
  ASSERT_EQ(plan["status"], "ok");
  EXPECT_EQ(plan["stats"]["reveal_step"], d + 1);
  EXPECT_EQ(plan["decision_step"], d);
  ExpectValid(p, plan);
}

// Appendix "Visualization of computational complexity": k = 5 agents, a pedestrian and a car
// with two futures each (m = 4), three basins per future; pairing turns 3^4 = 81 problems
// into 3.
json FiveAgentProblem() {
  json p = Base(1.5);
  const double ped_t[2] = {2.0, 2.3};  // the pedestrian crosses now or a little later
  const double car_t[2] = {4.5, 4.8};  // car y crosses at one of two times
  const double ped_p[2] = {0.7, 0.3};
  const double car_p[2] = {0.6, 0.4};
  json futures = json::array();
  for (int a = 0; a < 2; ++a) {
    for (int y = 0; y < 2; ++y) {
      json obs = json::array();
      obs.push_back(Rect("ped", ped_t[a], ped_t[a] + 1.0, 3.0, 4.0));
      obs.push_back(Rect("car_y", car_t[y], car_t[y] + 1.0, 3.0, 4.0));
      obs.push_back(Rect("car_far", 0.0, 5.0, 25.0, 30.0));     // far ahead: always yield
      obs.push_back(Rect("car_behind", 0.0, 5.0, -3.0, -1.0));  // behind: always ahead of it
      obs.push_back(Rect("car_late", 4.9, 5.0, 40.0, 41.0));    // beyond reach
      futures.push_back({{"name", "ped" + std::to_string(a) + "_y" + std::to_string(y)},
                         {"probability", ped_p[a] * car_p[y]},
                         {"obstacles", obs}});
    }
  }
  p["futures"] = futures;
  p["decision"] = {{"mode", "search"}, {"reveal_time", 1.5}};
  return p;
}

TEST(SpeedPlannerTest, FiveAgentsFourFuturesPairingTurns81ProblemsInto3) {
  const json p = FiveAgentProblem();
  const json plan = Solve(p);
  ASSERT_EQ(plan["status"], "ok");
  ExpectValid(p, plan);
  EXPECT_EQ(plan["stats"]["basins"], json({3, 3, 3, 3}));
  EXPECT_EQ(plan["stats"]["problems"], 3);

  PlannerOptions exhaustive;
  exhaustive.pairing = PlannerOptions::Pairing::kExhaustive;
  exhaustive.max_problems = 100;
  const json full = Solve(p, exhaustive);
  ASSERT_EQ(full["status"], "ok");
  ExpectValid(p, full);
  EXPECT_EQ(full["stats"]["problems"], 81);
  // the heuristic's loss, measured: exhaustive is never worse (longer delay, then cost)
  EXPECT_GE(full["decision_step"].get<int>(), plan["decision_step"].get<int>());
  if (plan["decision_step"] == full["decision_step"]) {
    EXPECT_LE(full["cost"].get<double>(), plan["cost"].get<double>() + 1e-6);
    // with basins this alike across futures the heuristic loses nothing here
    EXPECT_NEAR(full["cost"].get<double>(), plan["cost"].get<double>(), 1e-6);
  }
}

// The paper's Fig. 1: 80% the pedestrian walks on, 20% it crosses. The plan slows down without
// stopping, and its 20% branch still stops before the crossing.
json PedestrianProblem() {
  json p = Base(2.0);
  p["futures"] =
      json::array({json{{"name", "walks_on"}, {"probability", 0.8}, {"obstacles", json::array()}},
                   json{{"name", "crosses"},
                        {"probability", 0.2},
                        {"obstacles", json::array({Rect("ped", 1.5, 4.0, 4.0, 6.0)})}}});
  p["decision"] = {{"mode", "search"}, {"reveal_time", 1.0}};
  return p;
}

TEST(SpeedPlannerTest, PedestrianEightyTwentySlowsWithoutStoppingAndCanStillStop) {
  const json p = PedestrianProblem();
  const json plan = Solve(p);
  ASSERT_EQ(plan["status"], "ok");
  ExpectValid(p, plan);
  const int d = plan["decision_step"];
  EXPECT_EQ(d, 10);
  const json& walks = plan["branches"][0];
  const json& crosses = plan["branches"][1];
  EXPECT_EQ(crosses["decisions"][0], "after");
  // over the trunk the car keeps moving
  EXPECT_GT(MinOver(walks["v"], 0, d), 0.5);
  // but slower than the most-likely plan, which ignores the 20%
  json ml = p;
  ml["planner"] = "most_likely";
  const json bet = Solve(ml);
  ASSERT_EQ(bet["status"], "ok");
  EXPECT_LT(walks["v"][d].get<double>(), bet["branches"][0]["v"][d].get<double>() - 0.1);
  // the 20% branch stays short of the crossing while it is occupied
  for (int k = 15; k <= 40; ++k) EXPECT_LE(crosses["s"][k].get<double>(), 4.0 + 1e-4);
  // and the 80% branch speeds back up
  EXPECT_GT(walks["v"][50].get<double>(), walks["v"][d].get<double>());
}

TEST(SpeedPlannerTest, BaselinesGoThroughTheSameInterface) {
  json p = PedestrianProblem();
  p["planner"] = "most_likely";
  json plan = Solve(p);
  ASSERT_EQ(plan["branches"].size(), 1u);
  EXPECT_EQ(plan["branches"][0]["future"], "walks_on");
  EXPECT_EQ(plan["decision_step"], 50);
  ExpectValid(p, plan);
  p["planner"] = "conservative";
  plan = Solve(p);
  ASSERT_EQ(plan["status"], "ok");
  ASSERT_EQ(plan["branches"].size(), 2u);
  ExpectValid(p, plan);
  EXPECT_EQ(plan["branches"][0]["s"], plan["branches"][1]["s"]);
}

TEST(SpeedPlannerTest, FuturesBelowTheFloorAreDroppedAndSaidSo) {
  json p = PedestrianProblem();
  p["futures"][0]["probability"] = 0.9995;
  p["futures"][1]["probability"] = 0.0005;
  const json plan = Solve(p);
  ASSERT_EQ(plan["status"], "ok");
  EXPECT_EQ(plan["stats"]["dropped_futures"], json({"crosses"}));
  EXPECT_TRUE(plan["branches"][1]["dropped"].get<bool>());
  EXPECT_DOUBLE_EQ(plan["branches"][0]["probability"].get<double>(), 1.0);
  ExpectValid(p, plan);
}

// A fallback is the previous plan shifted only while it still avoids the current obstacles:
// here the measured state jumped into an obstacle (no basin holds s_0) that the previous
// plan's own path stays clear of.
TEST(SpeedPlannerTest, FallbackShiftsThePreviousPlanWhileItStillAvoidsTheObstacles) {
  SpeedPlanner planner;
  const PlanningProblem ok = ProblemFromJson(PedestrianProblem());
  const Plan first = planner.MakePlan(ok);
  ASSERT_EQ(first.status, PlanStatus::kOk);
  json jumped = PedestrianProblem();
  jumped["ego"]["s"] = 8.0;
  jumped["futures"][0]["obstacles"] = json::array({Rect("a", 0.0, 0.3, 7.9, 8.1)});
  const PlanningProblem bad = ProblemFromJson(jumped);
  const Plan second = planner.MakePlan(bad);
  EXPECT_EQ(second.status, PlanStatus::kFallback);
  EXPECT_DOUBLE_EQ(second.branches[0].trajectory.s[0], first.branches[0].trajectory.s[1]);
  EXPECT_EQ(second.branches[0].decisions[0], Side::kAfter);
  SpeedPlanner fresh;
  EXPECT_EQ(fresh.MakePlan(bad).status, PlanStatus::kEmergency);
}

// max_consecutive_fallbacks: the shifted plan serves N cycles in a row, then the planner
// brakes even though the shift would still avoid the obstacle; an ok plan starts the count
// again.
TEST(SpeedPlannerTest, AfterMaxConsecutiveFallbacksThePlannerBrakes) {
  PlannerOptions opts;
  opts.max_consecutive_fallbacks = 3;
  SpeedPlanner planner(opts);
  const PlanningProblem ok = ProblemFromJson(PedestrianProblem());
  json jumped = PedestrianProblem();
  jumped["ego"]["s"] = 8.0;  // inside an obstacle the previous plan stays clear of
  jumped["futures"][0]["obstacles"] = json::array({Rect("a", 0.0, 0.3, 7.9, 8.1)});
  const PlanningProblem bad = ProblemFromJson(jumped);
  for (int round = 0; round < 2; ++round) {
    ASSERT_EQ(planner.MakePlan(ok).status, PlanStatus::kOk) << round;
    for (int n = 1; n <= opts.max_consecutive_fallbacks; ++n) {
      EXPECT_EQ(planner.MakePlan(bad).status, PlanStatus::kFallback) << round << " " << n;
    }
    EXPECT_EQ(planner.MakePlan(bad).status, PlanStatus::kEmergency) << round;
    EXPECT_EQ(planner.MakePlan(bad).status, PlanStatus::kEmergency) << round;
  }
}

// Issue #9: an obstacle appears across the previous plan (here most_likely's full-speed plan
// for "walks_on", and then the pedestrian crosses right ahead): braking starts in that very
// cycle; the stale plan is not replayed.
TEST(SpeedPlannerTest, AnObstacleAcrossThePreviousPlanBrakesInThatCycle) {
  for (const char* kind : {"most_likely", "multi", "conservative"}) {
    SpeedPlanner planner;
    json p = PedestrianProblem();
    p["planner"] = kind;
    p["futures"][1]["obstacles"] = json::array();  // nothing to yield to yet
    const Plan first = planner.MakePlan(ProblemFromJson(p));
    ASSERT_EQ(first.status, PlanStatus::kOk) << kind;
    const BranchTrajectory& went = first.branches[0].trajectory;
    ASSERT_GT(went.v[1], 1.9) << kind;
    // next cycle: the car is where the plan said; a pedestrian is on the road 0.4 m ahead,
    // closer than any stop from 2 m/s, and the crossing is now the likely future
    json q = p;
    q["ego"] = {{"s", went.s[1]}, {"v", went.v[1]}, {"a", went.a[1]}};
    q["futures"][0]["probability"] = 0.1;
    q["futures"][1]["probability"] = 0.9;
    q["futures"][1]["obstacles"] =
        json::array({Rect("ped", 0.0, 3.0, went.s[1] + 0.4, went.s[1] + 1.0)});
    const Plan second = planner.MakePlan(ProblemFromJson(q));
    EXPECT_EQ(second.status, PlanStatus::kEmergency) << kind;
    const BranchTrajectory& brake = second.branches[0].trajectory;
    EXPECT_DOUBLE_EQ(brake.s[0], went.s[1]) << kind;  // from the measured state, not stale
    EXPECT_LT(brake.j[0], 0.0) << kind;               // braking from the first step
    EXPECT_LT(brake.a[1], went.a[1]) << kind;
    for (int k = 1; k <= second.horizon.steps; ++k) EXPECT_LE(brake.v[k], brake.v[k - 1]);
  }
}

// Issue #9: a car standing still inside an obstacle (an agent within the margin) cannot move
// and need not: holding still is an `ok` plan, cycle after cycle, until the way is free.
TEST(SpeedPlannerTest, WaitingAtRestWhereMovingIsInfeasibleIsAnOkPlan) {
  for (const char* kind : {"multi", "most_likely", "conservative"}) {
    SpeedPlanner planner;
    json p = PedestrianProblem();
    p["planner"] = kind;
    p["ego"] = {{"s", 3.0}, {"v", 0.0}, {"a", 0.0}};
    p["futures"][0]["obstacles"] = json::array({Rect("ped", 0.0, 1.5, 2.8, 3.6)});
    p["futures"][1]["obstacles"] = json::array({Rect("ped", 0.0, 2.5, 2.8, 3.6)});
    for (int cycle = 0; cycle < 3; ++cycle) {
      const Plan plan = planner.MakePlan(ProblemFromJson(p));
      EXPECT_EQ(plan.status, PlanStatus::kOk) << kind;
      EXPECT_TRUE(plan.stats.rest_wait) << kind;
      for (const PlanBranch& b : plan.branches) {
        EXPECT_EQ(b.trajectory.s.maxCoeff(), 3.0) << kind;
        EXPECT_EQ(b.trajectory.v.maxCoeff(), 0.0) << kind;
        EXPECT_EQ(b.decisions[0], Side::kNone) << kind;  // it stands inside: said so
      }
    }
    // the way is free: the plan moves again
    p["futures"][0]["obstacles"] = json::array();
    p["futures"][1]["obstacles"] = json::array();
    const Plan go = planner.MakePlan(ProblemFromJson(p));
    EXPECT_EQ(go.status, PlanStatus::kOk) << kind;
    EXPECT_FALSE(go.stats.rest_wait) << kind;
    EXPECT_GT(go.branches[0].trajectory.v[10], 0.5) << kind;
  }
  // moving (not at rest) into the same obstacle is an emergency, not a wait
  json moving = PedestrianProblem();
  moving["ego"] = {{"s", 3.0}, {"v", 0.5}, {"a", 0.0}};
  moving["futures"][0]["obstacles"] = json::array({Rect("ped", 0.0, 1.5, 2.8, 3.6)});
  SpeedPlanner planner;
  EXPECT_EQ(planner.MakePlan(ProblemFromJson(moving)).status, PlanStatus::kEmergency);
}

// Found in review: a reveal time beyond int range collapsed the trunk to d = 0.
TEST(SpeedPlannerTest, RevealTimesBeyondTheHorizonMeanTheHorizon) {
  json p = TwoFutureProblem();
  p["decision"] = {{"mode", "search"}, {"reveal_time", 3e8}};
  const json far = Solve(p);
  p["decision"] = {{"mode", "search"}, {"reveal_time", 100.0}};
  EXPECT_EQ(far["decision_step"], Solve(p)["decision_step"]);
  EXPECT_GT(far["decision_step"].get<int>(), 0);
}

// Found in review: with a floor of 0 a future of probability 0 reached the QP.
TEST(SpeedPlannerTest, ZeroProbabilityFuturesAreAlwaysDropped) {
  json p = PedestrianProblem();
  p["futures"][0]["probability"] = 1.0;
  p["futures"][1]["probability"] = 0.0;
  PlannerOptions o;
  o.probability_floor = 0.0;
  const json plan = Solve(p, o);
  ASSERT_EQ(plan["status"], "ok");
  EXPECT_EQ(plan["stats"]["dropped_futures"], json({"crosses"}));
  ExpectValid(p, plan);
}

// Found in review: an at-rest start still braking (v = 0, a < 0) at a coarse step was pruned
// as unreachable although the QP is feasible.
TEST(SpeedPlannerTest, AtRestWhileBrakingIsPlannable) {
  json p = Base(0.0, 25);
  p["dt"] = 0.2;
  p["ego"]["a"] = -1.0;
  p["futures"] =
      json::array({json{{"name", "free"}, {"probability", 1.0}, {"obstacles", json::array()}}});
  const json plan = Solve(p);
  EXPECT_EQ(plan["status"], "ok");
  ExpectValid(p, plan);
}

// Issue #12: {"s": 0, "v": 0, "a": -2} at dt = 0.1 has no trajectory that keeps the dynamics
// and v >= 0 (v_1 <= a_0 dt + j_max dt²/2 = -0.15): the car is at rest and nothing moving is
// feasible, so the plan holds it still (rest wait, README rule 7); it held v = 0 with a < 0 at
// steps 0 and 1. Now step 0 → 1 is the one rest step, and the next cycle, from the plan's
// step 1, plans normally.
TEST(SpeedPlannerTest, AStartAtRestWithNegativeAccelerationHasOneRestStep) {
  json p = Base(0.0);
  p["ego"]["a"] = -2.0;
  p["futures"] =
      json::array({json{{"name", "free"}, {"probability", 1.0}, {"obstacles", json::array()}}});
  SpeedPlanner planner;
  const Plan plan = planner.MakePlan(ProblemFromJson(p));
  EXPECT_EQ(plan.status, PlanStatus::kOk);
  EXPECT_TRUE(plan.stats.rest_wait);
  const BranchTrajectory& t = plan.branches[0].trajectory;
  int at_rest_braking = 0;
  for (int k = 0; k <= 50; ++k) at_rest_braking += (t.v[k] == 0.0 && t.a[k] < 0.0) ? 1 : 0;
  EXPECT_EQ(at_rest_braking, 1);  // the measured step 0 only
  EXPECT_EQ(t.a[1], 0.0);
  p["ego"]["a"] = t.a[1];
  const json next = Solve(p);
  EXPECT_EQ(next["status"], "ok");
  ExpectValid(p, next);
}

// A node budget that runs out still plans from the basins it found (basins_cut says so).
TEST(SpeedPlannerTest, ABudgetCutStillPlans) {
  json p = Base(2.0);
  json obs = json::array();
  for (int i = 0; i < 6; ++i) {
    const double t = 0.6 + 0.7 * i, s = 1.0 + 2.0 * i;
    obs.push_back(Rect("a" + std::to_string(i), t, t + 0.1, s, s + 0.05));
  }
  p["futures"] = json::array({json{{"name", "frogger"}, {"probability", 1.0}, {"obstacles", obs}}});
  PlannerOptions opts;
  opts.basins.node_budget = 10;
  const json plan = Solve(p, opts);
  EXPECT_EQ(plan["status"], "ok");
  EXPECT_GT(plan["stats"]["basins_cut"][0].get<int>(), 0);
  EXPECT_GT(plan["stats"]["basins"][0].get<int>(), 0);
  ExpectValid(p, plan);
}

TEST(SpeedPlannerTest, AnInvalidProblemThrowsTheValidationError) {
  PlanningProblem problem = ProblemFromJson(TwoFutureProblem());
  problem.weights.w_j = 0.0;  // what `plan` rejects must be rejected by the library too
  SpeedPlanner planner;
  try {
    planner.MakePlan(problem);
    ADD_FAILURE() << "planned an invalid problem";
  } catch (const ValidationError& e) {
    EXPECT_EQ(e.field(), "weights.w_j");
  }
  problem = ProblemFromJson(TwoFutureProblem());
  problem.futures[0].obstacles[0].samples[0].s_lo = std::nan("");
  EXPECT_THROW(planner.MakePlan(problem), ValidationError);
}

// Properties of every plan over random problems, checked by the test-side checker.
TEST(SpeedPlannerTest, RandomProblemsGiveValidPlans) {
  const char* env = std::getenv("DDPLAN_PROPERTY_CASES");
  const int cases = env ? std::atoi(env) : 300;
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int ok = 0;
  const char* kinds[] = {"multi", "multi", "most_likely", "conservative"};
  for (int c = 0; c < cases; ++c) {
    json p = Base(3.0 * u(rng), 20 + static_cast<int>(u(rng) * 40));
    // vary the step and the initial acceleration too (review: coarse steps, braking starts)
    const double dts[] = {0.05, 0.1, 0.2};
    p["dt"] = dts[c % 3];
    p["ego"]["a"] = -2.5 + 4.0 * u(rng);
    p["planner"] = kinds[c % 4];
    const int m = 1 + static_cast<int>(u(rng) * 4);
    json futures = json::array();
    double rest = 1.0;
    for (int i = 0; i < m; ++i) {
      const double prob = i == m - 1 ? rest : rest * (0.2 + 0.6 * u(rng));
      rest -= prob;
      json obs = json::array();
      const int k = static_cast<int>(u(rng) * 4);
      for (int o = 0; o < k; ++o) {
        const double t0 = u(rng) * 4, s0 = 1 + u(rng) * 10;
        if (u(rng) < 0.5) {
          obs.push_back(
              Rect("a" + std::to_string(o), t0, t0 + 0.3 + u(rng) * 2, s0, s0 + 0.3 + u(rng) * 2));
        } else {
          const double t1 = t0 + 0.5 + u(rng) * 2, v = 2 * u(rng) - 1;
          obs.push_back(
              {{"agent", "b" + std::to_string(o)},
               {"samples",
                {{t0, s0, s0 + 0.8}, {t1, s0 + v * (t1 - t0), s0 + 0.8 + v * (t1 - t0)}}}});
        }
      }
      futures.push_back(
          {{"name", "f" + std::to_string(i)}, {"probability", prob}, {"obstacles", obs}});
    }
    p["futures"] = futures;
    p["decision"] = u(rng) < 0.7 ? json{{"mode", "search"}, {"reveal_time", u(rng) * 3}}
                                 : json{{"mode", "fixed"}, {"t_d", u(rng) * 2}};
    const json plan = Solve(p);
    if (plan["status"] != "ok") {
      EXPECT_EQ(plan["status"], "emergency");  // a fresh planner has no plan to fall back on
      continue;
    }
    if (plan["stats"]["rest_wait"].get<bool>()) continue;  // sides after the fact, by design
    ++ok;
    const auto errors = testing::CheckPlan(p, plan);
    ASSERT_TRUE(errors.empty()) << "case " << c << ": " << errors.front() << "\n" << p.dump();
  }
  EXPECT_GT(ok, cases / 2);  // the generator must mostly make solvable problems
}

}  // namespace
}  // namespace ddp::planner
