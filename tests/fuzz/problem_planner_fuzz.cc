// libFuzzer target for the planning-problem parser and the planner behind it (`plan`'s path).
//
// Input: the bytes are a problem file (FORMATS.md §1). Oracles beyond "no crash, no
// sanitizer report":
//  - the parser either returns a problem or throws ProblemError naming a field (nothing else
//    escapes: an uncaught exception aborts, which libFuzzer reports);
//  - a parsed problem plans without throwing (tree_ipm, the car's backend), and the plan
//    satisfies the test-side checker (tests/planner/plan_checker: finite numbers, status,
//    dynamics, limits with the status's allowances, trunk up to d, declared sides, cost);
//  - planning the same problem again gives the same plan, bit for bit (determinism).
//
// Time per input stays bounded by caps on what is planned (the parser itself runs on every
// input): at most kMaxSteps steps, kMaxFutures futures, kMaxObstacles obstacles per future and
// kMaxSamples samples per band, and magnitudes of a 1/10-scale car (|s| ≤ 1e6 m, limits and
// ego speed/acceleration ≤ 1e3, dt in [1e-3, 10] s). The parser's own documented limits (issue
// 12) accept more; beyond ~1e6 m the 1e-4 m tolerance of FORMATS.md is below the rounding of
// s itself, so the checker could not judge such plans.

#include <cmath>
#include <cstdio>
#include <cstddef>
#include <cstdint>
#include <string>

#include "planner/decide/speed_planner.h"
#include "planner/io/plan_json.h"
#include "planner/io/problem_json.h"
#include "tests/planner/plan_checker.h"

namespace {

using nlohmann::json;
namespace pl = ddp::planner;

constexpr int kMaxSteps = 150;
constexpr std::size_t kMaxFutures = 8;
constexpr std::size_t kMaxObstacles = 12;
constexpr std::size_t kMaxSamples = 16;
constexpr double kMaxS = 1e6;
constexpr double kMaxDynamic = 1e3;

void Check(bool ok) {
  if (!ok) __builtin_trap();
}

bool Within(double x, double bound) { return std::abs(x) <= bound; }

// Whether the planner should be run on it (see the caps above).
bool Plannable(const pl::PlanningProblem& p) {
  const pl::Limits& l = p.limits;
  const pl::Weights& w = p.weights;
  if (p.horizon.steps > kMaxSteps || p.horizon.dt < 1e-3 || p.horizon.dt > 10) return false;
  if (!Within(p.ego.s, kMaxS) || !Within(p.ego.v, kMaxDynamic) || !Within(p.ego.a, kMaxDynamic))
    return false;
  for (double x : {l.v_max, l.a_min, l.a_max, l.j_min, l.j_max, w.v_ref}) {
    if (!Within(x, kMaxDynamic)) return false;
  }
  for (double x : {w.w_v, w.w_a, w.w_j, w.w_s}) {
    if (!Within(x, 1e6)) return false;
  }
  if (p.futures.size() > kMaxFutures) return false;
  for (const pl::Future& f : p.futures) {
    if (f.obstacles.size() > kMaxObstacles) return false;
    for (const pl::StObstacle& o : f.obstacles) {
      if (o.samples.size() > kMaxSamples) return false;
      for (const pl::BandSample& b : o.samples) {
        if (!Within(b.t, kMaxS) || !Within(b.s_lo, kMaxS) || !Within(b.s_hi, kMaxS)) return false;
      }
    }
  }
  return true;
}

// The parsed problem in the canonical form of FORMATS.md §1 (every default filled in,
// every obstacle as a band), so the checker judges the plan against what the planner saw.
json Canonical(const pl::PlanningProblem& p) {
  json futures = json::array();
  for (const pl::Future& f : p.futures) {
    json obstacles = json::array();
    for (const pl::StObstacle& o : f.obstacles) {
      json samples = json::array();
      for (const pl::BandSample& b : o.samples) samples.push_back({b.t, b.s_lo, b.s_hi});
      obstacles.push_back({{"agent", o.agent}, {"samples", samples}});
    }
    futures.push_back(
        {{"name", f.name}, {"probability", f.probability}, {"obstacles", obstacles}});
  }
  const pl::Limits& l = p.limits;
  const pl::Weights& w = p.weights;
  return json{{"dt", p.horizon.dt},
              {"steps", p.horizon.steps},
              {"ego", {{"s", p.ego.s}, {"v", p.ego.v}, {"a", p.ego.a}}},
              {"limits",
               {{"v_max", l.v_max}, {"a_min", l.a_min}, {"a_max", l.a_max}, {"j_min", l.j_min},
                {"j_max", l.j_max}}},
              {"weights",
               {{"v_ref", w.v_ref}, {"w_v", w.w_v}, {"w_a", w.w_a}, {"w_j", w.w_j},
                {"w_s", w.w_s}}},
              {"planner", pl::ToString(p.planner)},
              {"futures", futures}};
}

json WithoutTiming(json plan) {
  plan["stats"].erase("solve_ms");
  return plan;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  pl::PlanningProblem problem;
  try {
    problem = pl::ParseProblem(text);
  } catch (const pl::ProblemError& e) {
    // one line naming the field
    Check(!e.field().empty() && std::string(e.what()).find('\n') == std::string::npos);
    return 0;
  }
  if (!Plannable(problem)) return 0;
  pl::PlannerOptions options;
  options.solver = "tree_ipm";
  pl::SpeedPlanner planner(options);
  const json plan = pl::PlanToJson(planner.MakePlan(problem));
  // a fresh planner has no previous plan: ok or emergency, never fallback
  Check(plan["status"] == "ok" || plan["status"] == "emergency");
  const json canonical = Canonical(problem);
  const auto errors = ddp::planner::testing::CheckPlan(canonical, plan);
  if (!errors.empty()) {
    for (const std::string& e : errors) fprintf(stderr, "plan check: %s\n", e.c_str());
    __builtin_trap();
  }
  pl::SpeedPlanner again(options);
  Check(WithoutTiming(pl::PlanToJson(again.MakePlan(problem))) == WithoutTiming(plan));
  return 0;
}
