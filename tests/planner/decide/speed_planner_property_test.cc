// The property run of issue 12: random problems — feasible and infeasible, up to 8 futures,
// random limits and weights, initial states inside and outside the limits (v above v_max, a
// outside [a_min, a_max], at rest while braking) — planned by SpeedPlanner with every QP
// backend built in, each plan checked by the test-side checker (tests/planner/plan_checker:
// dynamics, limits with the status's allowances, trunk, declared sides, cost). A share of the
// problems is followed by an infeasible next cycle, so fallback plans are checked too.
//
// Deterministic: problem i is generated from seed kSeed + i alone, so a failure names the one
// seed that reproduces it. The test command runs DDPLAN_PROPERTY_PROBLEMS (default 400); the
// full run of the README is DDPLAN_PROPERTY_PROBLEMS=10000. DDPLAN_PROPERTY_FIRST starts at
// another index (DDPLAN_PROPERTY_FIRST=1234 DDPLAN_PROPERTY_PROBLEMS=1 replays problem 1234).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "planner/decide/speed_planner.h"
#include "planner/io/plan_json.h"
#include "planner/io/problem_json.h"
#include "planner/qp/qp_registry.h"
#include "tests/planner/plan_checker.h"

namespace ddp::planner {
namespace {

using nlohmann::json;

constexpr std::uint64_t kSeed = 12'000'000;

int EnvInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? std::atoi(v) : fallback;
}

class Gen {
 public:
  explicit Gen(std::uint64_t seed) : rng_(seed) {}
  double U(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }
  int I(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool P(double p) { return U(0.0, 1.0) < p; }

 private:
  std::mt19937_64 rng_;
};

// What a generated problem is meant to exercise.
struct CaseKind {
  bool infeasible = false;  // built so that no plan can be `ok`: the car starts inside a wall
  bool follow_up = false;   // plan an infeasible next cycle after it (a fallback is expected)
};

// A wall around the ego's position over the whole horizon: step 0 already lies strictly
// inside it, so no trajectory from the measured state keeps clear of it.
json WallAround(double s, double horizon) {
  return json{{"agent", "wall"}, {"t0", 0.0}, {"t1", horizon}, {"s_lo", s - 0.5},
              {"s_hi", s + 1e3}};
}

json Obstacle(Gen& g, const std::string& agent, double s0, double horizon) {
  const double t0 = g.U(-0.5, horizon), lo = s0 + g.U(-3.0, 20.0);
  if (g.P(0.5)) {
    const double t1 = t0 + g.U(0.0, 3.0);
    return json{{"agent", agent}, {"t0", t0}, {"t1", t1}, {"s_lo", lo},
                {"s_hi", lo + g.U(0.0, 3.0)}};
  }
  // a band: an agent moving along (or against) the path, 1..4 samples
  const int n = g.I(1, 4);
  const double speed = g.U(-2.0, 3.0), width = g.U(0.2, 2.5);
  json samples = json::array();
  double t = t0, s = lo;
  for (int i = 0; i < n; ++i) {
    samples.push_back({t, s, s + width * g.U(0.5, 1.5)});
    const double step = g.U(0.2, 2.0);
    t += step;
    s += speed * step * g.U(0.5, 1.5);
  }
  return json{{"agent", agent}, {"samples", samples}};
}

json Generate(std::uint64_t seed, CaseKind* kind_out) {
  Gen g(seed);
  CaseKind& c = *kind_out;
  json p;
  const double dts[] = {0.05, 0.1, 0.1, 0.2, 0.25};
  const double dt = dts[g.I(0, 4)];
  const int steps = g.I(5, 60);
  const double horizon = dt * steps;
  p["dt"] = dt;
  p["steps"] = steps;
  const double v_max = g.U(0.3, 6.0), a_max = g.U(0.2, 4.0), a_min = -g.U(0.3, 6.0);
  const double j_max = g.U(0.5, 30.0), j_min = -g.U(0.5, 30.0);
  p["limits"] = {{"v_max", v_max}, {"a_min", a_min}, {"a_max", a_max}, {"j_min", j_min},
                 {"j_max", j_max}};
  if (g.P(0.8)) {
    p["weights"] = {{"v_ref", g.U(0.0, 1.3 * v_max)}, {"w_v", g.U(0.0, 5.0)},
                    {"w_a", g.U(0.0, 5.0)},           {"w_j", g.U(0.001, 2.0)},
                    {"w_s", g.U(0.0, 1.0)}};
  }
  // the measured state: inside the limits, or outside them as a real estimate can be
  const double s0 = g.P(0.5) ? 0.0 : g.U(-100.0, 1000.0);
  double v0 = 0.0, a0 = 0.0;
  const int kind = g.I(0, 9);
  if (kind <= 4) {
    v0 = g.U(0.0, v_max), a0 = g.U(a_min, a_max);
  } else if (kind == 5) {
    v0 = v_max * g.U(1.0, 1.6), a0 = g.U(a_min, a_max);  // too fast
  } else if (kind == 6) {
    v0 = g.U(0.0, v_max), a0 = a_max + g.U(0.0, 3.0);  // accelerating harder than a_max
  } else if (kind == 7) {
    v0 = g.U(0.0, v_max), a0 = a_min - g.U(0.0, 3.0);  // braking harder than a_min
  } else if (kind == 8) {
    v0 = 0.0, a0 = g.P(0.5) ? 0.0 : g.U(a_min, 0.0);  // at rest, maybe still braking
  } else {
    v0 = v_max * g.U(1.0, 1.5), a0 = a_max + g.U(0.0, 2.0);  // everything outside
  }
  p["ego"] = {{"s", s0}, {"v", v0}, {"a", a0}};
  const int r = g.I(0, 9);
  p["planner"] = r < 7 ? "multi" : r < 9 ? "most_likely" : "conservative";
  const int dm = g.I(0, 3);
  if (dm == 1) p["decision"] = {{"mode", "search"}, {"reveal_time", g.U(0.0, 1.5 * horizon)}};
  if (dm == 2) p["decision"] = {{"mode", "fixed"}, {"t_d", g.U(0.0, horizon)}};
  if (dm == 3) p["decision"] = {{"mode", "search"}};

  // m futures with random probabilities; some below the planner's floor, some exactly 0
  const int m = g.P(0.3) ? g.I(5, 8) : g.I(1, 4);
  std::vector<double> w(m);
  for (double& x : w) x = g.P(0.1) ? 0.0 : g.P(0.1) ? 1e-4 : g.U(0.05, 1.0);
  w[g.I(0, m - 1)] += 0.1;  // never all zero
  double sum = 0.0;
  for (double x : w) sum += x;
  c.infeasible = g.P(0.08);
  json futures = json::array();
  for (int i = 0; i < m; ++i) {
    json obs = json::array();
    const int k = g.I(0, 4);
    for (int o = 0; o < k; ++o) obs.push_back(Obstacle(g, "a" + std::to_string(o), s0, horizon));
    if (c.infeasible) obs.push_back(WallAround(s0, horizon));
    futures.push_back({{"name", "f" + std::to_string(i)}, {"probability", w[i] / sum},
                       {"obstacles", obs}});
  }
  p["futures"] = futures;
  c.follow_up = !c.infeasible && g.P(0.15);
  return p;
}

struct Tally {
  std::map<std::string, int> status;  // "ok", "fallback", "emergency"
  int follow_up_fallbacks = 0;        // infeasible next cycles the previous plan served
  int checked = 0;
  double max_ms = 0.0, total_ms = 0.0;
};

TEST(SpeedPlannerPropertyTest, RandomProblemsPlanWithinTheContract) {
  const int count = EnvInt("DDPLAN_PROPERTY_PROBLEMS", 400);
  const int first = EnvInt("DDPLAN_PROPERTY_FIRST", 0);
  // backends other than tree_ipm plan every n-th problem: 10 in the test command, every one
  // when DDPLAN_PROPERTY_PROBLEMS asks for a run of its own
  const int ipopt_every = std::max(
      1, EnvInt("DDPLAN_PROPERTY_OTHER_EVERY", std::getenv("DDPLAN_PROPERTY_PROBLEMS") ? 1 : 10));
  std::vector<std::string> failures;
  std::map<std::string, Tally> tallies;  // per backend
  int infeasible = 0, follow_ups = 0;
  int compared = 0, disagreements = 0;  // first-cycle status of tree_ipm vs the other backends
  for (int i = first; i < first + count; ++i) {
    if (count >= 2000 && (i - first) % 1000 == 0) {
      std::cout << "[ property ] at problem " << i << ", " << failures.size() << " failures"
                << std::endl;  // long runs: progress
    }
    const std::uint64_t seed = kSeed + static_cast<std::uint64_t>(i);
    CaseKind c;
    const json generated = Generate(seed, &c);
    infeasible += c.infeasible ? 1 : 0;
    follow_ups += c.follow_up ? 1 : 0;
    const std::string tag = "problem " + std::to_string(i) + " (seed " + std::to_string(seed) + ")";
    PlanningProblem problem;
    try {
      problem = ProblemFromJson(generated);
    } catch (const ProblemError& e) {
      failures.push_back(tag + ": the generator made an invalid problem: " + e.what());
      continue;
    }
    std::string tree_status;
    for (const std::string& backend : QpSolverNames()) {
      // the reference backend is ~300 times slower: in the test command, every 10th problem
      if (backend != "tree_ipm" && i % ipopt_every != 0) continue;
      Tally& t = tallies[backend];
      PlannerOptions opts;
      opts.solver = backend;
      SpeedPlanner planner(opts);
      auto note = [&](const std::string& what) {
        failures.push_back(tag + " [" + backend + "]: " + what);
      };
      auto plan_and_check = [&](const json& pj, const PlanningProblem& pp,
                                const json* previous) -> json {
        const auto t0 = std::chrono::steady_clock::now();
        json plan;
        try {
          plan = PlanToJson(planner.MakePlan(pp));
        } catch (const std::exception& e) {
          note(std::string("MakePlan threw: ") + e.what());
          return json();
        }
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        t.max_ms = std::max(t.max_ms, ms);
        t.total_ms += ms;
        ++t.checked;
        testing::CheckOptions opt;
        opt.previous = previous;
        try {
          const auto errors = testing::CheckPlan(pj, plan, opt);
          for (const std::string& e : errors) note(e);
          // replaying one problem prints what failed in full
          if (!errors.empty() && count == 1) {
            std::cout << "problem: " << pj.dump() << "\nplan: " << plan.dump() << "\n";
          }
        } catch (const std::exception& e) {
          note(std::string("the plan is not JSON of FORMATS.md §2: ") + e.what());
          return json();
        }
        ++t.status[plan["status"].get<std::string>()];
        return plan;
      };
      const json plan = plan_and_check(generated, problem, nullptr);
      if (plan.is_null()) continue;
      if (backend == "tree_ipm") {
        tree_status = plan["status"];
      } else if (!tree_status.empty()) {
        ++compared;
        disagreements += plan["status"] != tree_status ? 1 : 0;
      }
      // a fresh planner has nothing to fall back on
      if (plan["status"] == "fallback") note("a fresh planner returned a fallback");
      // inside a wall nothing moving is feasible; at rest, waiting is the plan (rule 7)
      if (c.infeasible && plan["status"] == "ok" && !plan["stats"].value("rest_wait", false)) {
        note("ok although the car starts inside a wall");
      }
      if (!c.follow_up || plan["status"] != "ok") continue;
      // the next cycle: the measured state jumps 1 km ahead into a short obstacle (no basin
      // holds s_0) that the previous plan, far behind it, stays clear of. README rule 7: a
      // car at rest waits (ok, rest_wait); a moving one takes the previous plan shifted if it
      // still avoids every current obstacle of the revealed future (fallback, which the
      // checker verifies against the previous plan and the obstacles' sides), else brakes at
      // once (emergency)
      json next = generated;
      const double jumped = generated["ego"]["s"].get<double>() + 1e3;
      next["ego"]["s"] = jumped;
      for (json& f : next["futures"]) {
        f["obstacles"].push_back(json{{"agent", "jump"}, {"t0", 0.0}, {"t1", 0.3},
                                      {"s_lo", jumped - 0.1}, {"s_hi", jumped + 0.1}});
      }
      const json fb = plan_and_check(next, ProblemFromJson(next), &plan);
      if (fb.is_null()) continue;
      const bool at_rest = next["ego"]["v"].get<double>() <= 0.01 &&
                           next["ego"].value("a", 0.0) <= 0.01;
      const bool rest_wait = fb["status"] == "ok" && fb["stats"].value("rest_wait", false);
      if (at_rest ? !rest_wait : fb["status"] == "ok") {
        note("an infeasible cycle after an ok plan gave " + fb["status"].get<std::string>() +
             (at_rest ? ", not a rest wait" : ", not fallback or emergency"));
      }
      if (fb["status"] == "fallback") ++tallies[backend].follow_up_fallbacks;
    }
  }
  for (const auto& [backend, t] : tallies) {
    std::cout << "[ property ] " << backend << ": " << t.checked << " plans (";
    for (const auto& [status, n] : t.status) std::cout << status << " " << n << ", ";
    std::cout << "mean " << (t.checked ? t.total_ms / t.checked : 0.0) << " ms, max "
              << t.max_ms << " ms; " << t.follow_up_fallbacks
              << " infeasible next cycles served by the shifted previous plan)\n";
  }
  std::cout << "[ property ] " << count << " problems from index " << first << " ("
            << infeasible << " walled in, " << follow_ups << " with an infeasible next cycle), "
            << failures.size() << " failures; first-cycle status differs between backends in "
            << disagreements << " of " << compared << "\n";
  for (size_t i = 0; i < failures.size() && i < 40; ++i) ADD_FAILURE() << failures[i];
  EXPECT_TRUE(failures.empty()) << failures.size() << " failures in all";
  // the generator must keep making solvable problems, or the run checks little
  for (const auto& [backend, t] : tallies) {
    EXPECT_GT(t.status.count("ok") ? t.status.at("ok") : 0, t.checked / 4) << backend;
    // and the honest fallback must be exercised, not only the stop
    if (follow_ups >= 20) {
      EXPECT_GT(t.follow_up_fallbacks, 0) << backend;
    }
  }
}

}  // namespace
}  // namespace ddp::planner
