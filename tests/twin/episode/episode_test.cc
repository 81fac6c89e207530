#include "twin/episode/episode.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/test_paths.h"
#include "tests/twin/crossing_scenario.h"
#include "tests/twin/mujoco_test_fixture.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {
namespace {

using nlohmann::json;

// tests/twin/crossing_scenario.h, its pedestrian really crossing, over 4 s.
const std::string kMayCross = testing::CrossingScenarioYaml("may_cross", "4.0", "crosses");

// The same, with noisy observations, for 1.5 s (15 cycles).
std::string Noisy() {
  std::string s = kMayCross;
  s.replace(s.find("duration: 4.0"), 13, "duration: 1.5");
  return s + "observation_noise: {position: 0.03}\nseed: 5\n";
}

// No agents: a straight drive along the ego lane.
std::string Empty(double speed, double v_ref, double goal, double duration) {
  return "name: empty\nscene: street\nduration: " + std::to_string(duration) +
         "\nego:\n  path: [[0.0, -0.3], [20.0, -0.3]]\n  speed: " + std::to_string(speed) +
         "\n  goal: " + std::to_string(goal) +
         "\n  limits: {v_max: 2.5, a_min: -3.0, a_max: 1.5, j_min: -10.0, j_max: 10.0}\n"
         "  weights: {v_ref: " +
         std::to_string(v_ref) + "}\n";
}

class EpisodeTest : public testing::MujocoTest {
 protected:
  Scenario Parse(const std::string& text) { return ParseScenario(text, "test.yaml", Models()); }

  // Runs with truth future of agent ped (if given), recording the plans without solve_ms.
  RunMetrics Run(Scenario sc, planner::PlannerKind planner, const std::string& truth = "",
                 std::optional<std::uint64_t> seed = std::nullopt,
                 std::vector<json>* plans = nullptr) {
    if (!truth.empty()) OverrideTruth(sc, "ped", truth);
    EpisodeOptions opt;
    opt.planner = planner;
    opt.seed = seed;
    if (plans != nullptr) {
      opt.on_plan = [plans](const json& plan, double t) {
        json p = plan;
        p["stats"].erase("solve_ms");  // wall clock
        p["t"] = t;
        plans->push_back(std::move(p));
      };
    }
    return RunEpisode(sc, Models(), opt);
  }
};

// Every metric except the wall-clock ones.
json Deterministic(const RunMetrics& m) {
  json j = ToJson(m);
  j.erase("plan_ms");
  j.erase("wall_time_s");
  return j;
}

TEST_F(EpisodeTest, SameSeedGivesBitIdenticalRunsAndAnotherSeedDoesNot) {
  const Scenario sc = Parse(Noisy());
  ASSERT_GT(sc.observation_noise.position, 0.0);
  std::vector<json> plans_a, plans_b, plans_c;
  const RunMetrics a = Run(sc, planner::PlannerKind::kMulti, "", 11, &plans_a);
  const RunMetrics b = Run(sc, planner::PlannerKind::kMulti, "", 11, &plans_b);
  const RunMetrics c = Run(sc, planner::PlannerKind::kMulti, "", 12, &plans_c);

  // json compares numbers with ==: bit-identical doubles
  EXPECT_EQ(Deterministic(a), Deterministic(b));
  ASSERT_EQ(plans_a.size(), plans_b.size());
  ASSERT_EQ(plans_a.size(), static_cast<size_t>(a.cycles));
  for (size_t k = 0; k < plans_a.size(); ++k) {
    EXPECT_EQ(plans_a[k], plans_b[k]) << "cycle " << k;
  }
  EXPECT_EQ(a.seed, 11u);
  EXPECT_EQ(c.seed, 12u);
  // the noise reaches the planner: a different seed changes what it plans
  EXPECT_NE(plans_a, plans_c);
}

TEST_F(EpisodeTest, MultiSlowsForAPossibleCrosserThatMostLikelyHits) {
  const Scenario sc = Parse(kMayCross);
  std::vector<json> plans;
  const RunMetrics multi = Run(sc, planner::PlannerKind::kMulti, "crosses", std::nullopt, &plans);
  const RunMetrics likely = Run(sc, planner::PlannerKind::kMostLikely, "crosses");

  EXPECT_FALSE(multi.collided) << "at " << multi.first_collision_s.value_or(-1);
  EXPECT_GT(multi.min_clearance_m, 0.05);
  EXPECT_LT(multi.min_speed_mps, 1.0) << "multi should yield to the crosser";
  // most_likely bets on the walker: the turn comes too late, and it collides after it (its
  // fault, with no time to collision left then) or, saved by the stack's fail-safe stop,
  // brakes at its limit (P6's reading)
  if (likely.collided) {
    ASSERT_TRUE(likely.first_collision_s.has_value());
    EXPECT_GT(*likely.first_collision_s, 2.0);  // after the turn
    EXPECT_TRUE(likely.at_fault_collided);
    EXPECT_EQ(likely.first_at_fault_collision_s, likely.first_collision_s);
    EXPECT_EQ(likely.min_time_to_collision_s, 0.0);
  } else {
    EXPECT_GE(likely.max_brake_decel_mps2, 0.8 * 3.0) << "min clearance " << likely.min_clearance_m;
  }
  EXPECT_FALSE(multi.at_fault_collided);
  ASSERT_TRUE(multi.min_time_to_collision_s.has_value());  // it came within 3 s of it
  EXPECT_GT(*multi.min_time_to_collision_s, 0.0);

  // before the pedestrian turns, multi keeps both futures open with a shared trunk
  int delayed = 0;
  for (const json& p : plans) {
    if (p["t"].get<double>() < 2.0 && p["status"] == "ok" && p["branches"].size() == 2 &&
        p["decision_step"].get<int>() > 0) {
      ++delayed;
    }
  }
  EXPECT_GE(delayed, 5);
}

// tests/twin/scenarios/rear_ended_stopped.yaml: the ego stands behind a parked car and a
// scripted car runs into its rear (and shoves it into the parked one): it collided, and not
// at fault, whichever planner drives.
TEST_F(EpisodeTest, AStoppedEgoRearEndedCollidesNotAtFault) {
  const Scenario sc = LoadScenario(
      ddp::test::SourceDir() / "tests/twin/scenarios/rear_ended_stopped.yaml", Models());
  for (const planner::PlannerKind k : planner::kAllPlanners) {
    const RunMetrics m = Run(sc, k);
    EXPECT_TRUE(m.collided) << planner::ToString(k);
    // the follower's rear face reaches the ego's rear (x ≈ -0.1) from -3.5 + 0.29 at 1.5 m/s
    ASSERT_TRUE(m.first_collision_s.has_value());
    EXPECT_NEAR(*m.first_collision_s, 2.07, 0.1) << planner::ToString(k);
    EXPECT_FALSE(m.at_fault_collided) << planner::ToString(k);
    EXPECT_EQ(m.at_fault_collisions, 0);
    EXPECT_FALSE(m.first_at_fault_collision_s);
    EXPECT_EQ(m.min_time_to_collision_s, 0.0);
  }
}

// A run somebody draws has the agents' visual bodies, a headless one not (they cost it ~15 %
// of its time): the physics is the same bits either way, contacts included (the rear-ended
// scenario collides; five_agents has cars and pedestrians).
TEST_F(EpisodeTest, TheAgentsVisualBodiesNeverChangeTheRun) {
  for (const char* file :
       {"tests/twin/scenarios/rear_ended_stopped.yaml", "models/scenarios/five_agents.yaml"}) {
    const Scenario sc = LoadScenario(ddp::test::SourceDir() / file, Models());
    std::vector<json> plans[2];
    json metrics[2];
    for (const bool drawn : {false, true}) {
      EpisodeOptions opt;
      opt.drawn = drawn;
      opt.on_plan = [&plans, drawn](const json& plan, double t) {
        json p = plan;
        p["stats"].erase("solve_ms");  // wall clock
        p["t"] = t;
        plans[drawn ? 1 : 0].push_back(std::move(p));
      };
      metrics[drawn ? 1 : 0] = Deterministic(RunEpisode(sc, Models(), opt));
    }
    EXPECT_EQ(metrics[0], metrics[1]) << file;
    EXPECT_EQ(plans[0], plans[1]) << file;
    EXPECT_FALSE(plans[0].empty()) << file;
  }
}

TEST_F(EpisodeTest, DelayingTheDecisionBeatsConservativeWhenNobodyCrosses) {
  Scenario sc = Parse(kMayCross);
  sc.duration = 3.0;  // the futures separate at 2 s; multi then speeds up
  const RunMetrics multi = Run(sc, planner::PlannerKind::kMulti, "walks_on");
  const RunMetrics conservative = Run(sc, planner::PlannerKind::kConservative, "walks_on");
  EXPECT_FALSE(multi.collided);
  EXPECT_FALSE(conservative.collided);
  // conservative yields to the crosser that never comes; multi, once it sees, drives on
  EXPECT_GT(multi.progress_m, conservative.progress_m + 0.2);
  EXPECT_GT(multi.min_speed_mps, conservative.min_speed_mps);
}

// Two agents (a crosser and a car that sets off at 0.5 s) observed at every planning cycle.
std::string TwoAgents(const std::string& noise) {
  std::string s = kMayCross;
  s.replace(s.find("duration: 4.0"), 13, "duration: 1.5");
  return s + R"(  - name: car
    type: car
    size: [0.58, 0.31]
    futures:
      - name: drives
        path: [[9.0, 0.3], [-5.0, 0.3]]
        speed: [[0.5, 0.0], [1.0, 1.0]]
observation_noise: {position: )" +
         noise + "}\nseed: 3\n";
}

TEST_F(EpisodeTest, EveryObservationOfEveryAgentIsOnItsScript) {
  // exact observations must be the script's pose at their time; noisy ones within 6 σ of it
  for (const double noise : {0.0, 0.02}) {
    const Scenario sc = Parse(TwoAgents(std::to_string(noise)));
    EpisodeOptions opt;
    int checked = 0;
    double worst = 0.0;
    opt.on_stack = [&](const planner::AutonomyStack& stack, double t) {
      if (!stack.watch().planned) return;
      for (size_t i = 0; i < sc.agents.size(); ++i) {
        const std::optional<planner::AgentObservation>& o = stack.beliefs()[i].last_observation();
        ASSERT_TRUE(o.has_value()) << sc.agents[i].name << " at " << t;
        ASSERT_DOUBLE_EQ(o->t, t);
        const planner::Pose2 script = sc.agents[i].Truth().Motion().PoseAt(o->t);
        const double off = std::hypot(o->x - script.x, o->y - script.y);
        worst = std::max(worst, off);
        EXPECT_LE(off, noise == 0.0 ? 1e-12 : 6.0 * noise)
            << sc.agents[i].name << " observed at (" << o->x << ", " << o->y << ") at t = " << t
            << ", its script has it at (" << script.x << ", " << script.y << ")";
        ++checked;
      }
    };
    const RunMetrics m = RunEpisode(sc, Models(), opt);
    EXPECT_EQ(checked, 2 * m.cycles);  // every cycle, both agents, the first included
    EXPECT_GE(m.cycles, 15);
    if (noise > 0.0) {
      EXPECT_GT(worst, 0.0);  // the noise is there
    }
  }
}

TEST_F(EpisodeTest, TheGoalEndsTheRun) {
  const Scenario sc = Parse(Empty(1.5, 1.5, 3.0, 10.0));
  int ticks = 0;
  double last_t = 0.0;
  EpisodeOptions opt;
  opt.on_tick = [&](const World& w, double t) {
    ++ticks;
    last_t = t;
    EXPECT_DOUBLE_EQ(w.time(), t);
  };
  const RunMetrics m = RunEpisode(sc, Models(), opt);
  ASSERT_TRUE(m.reached_goal);
  ASSERT_TRUE(m.time_to_goal_s.has_value());
  EXPECT_NEAR(*m.time_to_goal_s, 3.0 / 1.5, 0.15);
  EXPECT_DOUBLE_EQ(m.sim_time_s, *m.time_to_goal_s);  // it stopped there, not at duration
  EXPECT_GE(m.progress_m, 3.0);
  EXPECT_LT(m.progress_m, 3.0 + 1.6 * 0.02 + 1e-6);  // at most one tick past the goal
  EXPECT_EQ(m.cycles, (ticks + 4) / 5);              // a plan every fifth tick, from the first
  EXPECT_EQ(ticks, static_cast<int>(std::lround(m.sim_time_s * 50.0)));
  EXPECT_DOUBLE_EQ(last_t, m.sim_time_s);
  EXPECT_FALSE(m.collided);
  EXPECT_TRUE(m.truth.empty());
}

// Issue #12: duration 42949673 s at 50 Hz is 2147483650 ticks, which wrapped an int to a run
// of 0 cycles. The loader refuses such a duration (scenario_limits.h); the episode itself
// counts in 64 bits and refuses a count no double holds exactly.
TEST_F(EpisodeTest, ALongDurationCountsItsTicksIn64Bits) {
  Scenario sc = Parse(Empty(1.5, 1.5, 1.0, 10.0));
  sc.duration = 42949673.0;
  const RunMetrics m = RunEpisode(sc, Models(), {});
  EXPECT_TRUE(m.reached_goal);  // the goal (1 m away) ends it, not a wrapped tick count
  EXPECT_GT(m.cycles, 0);
  EXPECT_LT(m.sim_time_s, 2.0);
  sc.duration = 1e300;
  EXPECT_THROW(RunEpisode(sc, Models(), {}), std::invalid_argument);
}

TEST_F(EpisodeTest, WithoutAgentsItDrivesToTheGoalAtAboutVRef) {
  const Scenario sc = Parse(Empty(0.5, 1.5, 6.0, 8.0));
  std::vector<double> speeds;  // true speed at 50 Hz
  EpisodeOptions opt;
  opt.on_tick = [&speeds](const World& w, double) { speeds.push_back(w.Ego().speed); };
  const RunMetrics m = RunEpisode(sc, Models(), opt);
  ASSERT_TRUE(m.reached_goal);
  EXPECT_EQ(m.fallbacks, 0);
  EXPECT_EQ(m.emergencies, 0);
  ASSERT_GT(speeds.size(), 150u);
  // the last second: cruising at v_ref
  double sum = 0.0;
  for (size_t k = speeds.size() - 50; k < speeds.size(); ++k) {
    EXPECT_NEAR(speeds[k], 1.5, 0.1) << "tick " << k;
    sum += speeds[k];
  }
  EXPECT_NEAR(sum / 50.0, 1.5, 0.05);
  // accelerating from 0.5 at up to a_max = 1.5 m/s², then cruising
  EXPECT_LT(*m.time_to_goal_s, 6.0 / 1.5 + 1.0);
  EXPECT_GT(*m.time_to_goal_s, 6.0 / 1.5);
}

TEST_F(EpisodeTest, OnTickIsCalledAfterEveryTrackingTick) {
  const Scenario sc = Parse(Empty(1.0, 1.0, 15.0, 1.0));
  for (const double rate : {50.0, 100.0}) {
    std::vector<double> times;
    EpisodeOptions opt;
    opt.rates.track_rate_hz = rate;
    opt.on_tick = [&times](const World& w, double t) {
      EXPECT_DOUBLE_EQ(w.time(), t);
      times.push_back(t);
    };
    const RunMetrics m = RunEpisode(sc, Models(), opt);
    EXPECT_FALSE(m.reached_goal);
    ASSERT_EQ(times.size(), static_cast<size_t>(rate)) << "1 s at " << rate << " Hz";
    for (size_t k = 0; k < times.size(); ++k) {
      EXPECT_NEAR(times[k], static_cast<double>(k + 1) / rate, 1e-9);
    }
    EXPECT_DOUBLE_EQ(times.back(), m.sim_time_s);
    EXPECT_EQ(m.cycles, 10);
  }
}

// A stop (twin run's signals) ends the run at the tick it is asked, as a lost link does.
TEST_F(EpisodeTest, AStopEndsTheRunAtThatTickAsALostLinkDoes) {
  const Scenario sc = Parse(Empty(1.0, 1.0, 15.0, 4.0));
  for (const char* bridge : {"memory", "pty"}) {
    int asked = 0;
    EpisodeOptions opt;
    opt.bridge = BridgeSpec::Parse(bridge);
    opt.stop = [&asked]() -> std::optional<std::string> {
      if (++asked <= 25) return std::nullopt;  // 25 ticks: 0.5 s
      return "stopped by SIGTERM";
    };
    const RunMetrics m = RunEpisode(sc, Models(), opt);
    EXPECT_EQ(m.link_lost, "stopped by SIGTERM") << bridge;
    EXPECT_NEAR(m.sim_time_s, 0.5, 1e-9) << bridge;
    EXPECT_EQ(asked, 26) << bridge;
    EXPECT_FALSE(m.reached_goal) << bridge;
  }
}

}  // namespace
}  // namespace ddp::twin
