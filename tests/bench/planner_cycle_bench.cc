// cycle/k<K>/m<M>: one whole planning cycle — ST obstacles to the chosen plan, basins,
// approximate profiles, pairing, QPs and the decision-time search — for K agents crossing
// the ego path and M joint futures (log2 M agents with two hypotheses each).
// cycle_failsafe/k<K>/m<M>: the same cycle as the stack runs it, with the fail-safe stop checked
// against the union of every future's obstacles (planner/decide/failsafe.h).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "planner/decide/speed_planner.h"

namespace ddp::planner {
namespace {

PlanningProblem CycleProblem(int k, int m) {
  PlanningProblem p;
  p.horizon = {0.1, 50};
  p.ego = {0.0, 2.0, 0.0};
  p.limits = {3.0, -3.0, 2.0, -10.0, 10.0};
  p.decision.mode = DecisionConfig::Mode::kSearch;
  p.decision.reveal_time = 1.5;
  const int uncertain = static_cast<int>(std::round(std::log2(m)));
  for (int f = 0; f < m; ++f) {
    Future fut;
    fut.name = "f" + std::to_string(f);
    fut.probability = 1.0 / m;
    for (int a = 0; a < k; ++a) {
      // agents cross at staggered places and times; an uncertain agent crosses early or late
      const double s_lo = 3.0 + 2.2 * a;
      double t0 = 0.8 + 0.45 * a;
      if (uncertain <= k) {
        if (a < uncertain && ((f >> a) & 1)) t0 += 0.6;
      } else if (a == 0) {
        t0 += 0.3 * f;  // fewer agents than bits: the one agent has m hypotheses
      }
      if (a % 3 == 2) {
        // a car moving along the path ahead: a band, not a rectangle
        fut.obstacles.push_back(
            StObstacle{"agent" + std::to_string(a),
                       {{t0, s_lo, s_lo + 0.6}, {t0 + 1.5, s_lo + 1.5, s_lo + 2.1}}});
      } else {
        fut.obstacles.push_back(
            StObstacle::Rectangle("agent" + std::to_string(a), t0, t0 + 0.8, s_lo, s_lo + 0.5));
      }
    }
    p.futures.push_back(std::move(fut));
  }
  return p;
}

void BM_Cycle(benchmark::State& state, int k, int m, bool failsafe) {
  const PlanningProblem problem = CycleProblem(k, m);
  FailsafeRequest request;
  for (const Future& f : problem.futures) {
    request.occupancy.insert(request.occupancy.end(), f.obstacles.begin(), f.obstacles.end());
  }
  SpeedPlanner planner;
  std::vector<double> ms;
  int ok = 0;
  for (auto _ : state) {
    planner.Reset();  // the same cold cycle every time: no fallback state carried over
    const Plan plan = failsafe ? planner.MakePlan(problem, request) : planner.MakePlan(problem);
    benchmark::DoNotOptimize(plan.cost);
    ms.push_back(plan.stats.solve_ms);
    ok += plan.status == PlanStatus::kOk;
  }
  std::sort(ms.begin(), ms.end());
  const auto pct = [&ms](double q) {
    return ms[std::min(ms.size() - 1, static_cast<size_t>(q * ms.size()))];
  };
  state.counters["p50_ms"] = pct(0.50);
  state.counters["p95_ms"] = pct(0.95);
  state.counters["ok_fraction"] = static_cast<double>(ok) / static_cast<double>(ms.size());
}

void Register() {
  for (int k : {1, 5, 16}) {
    for (int m : {1, 4, 8}) {
      for (const bool failsafe : {false, true}) {
        benchmark::RegisterBenchmark(
            ((failsafe ? "cycle_failsafe/k" : "cycle/k") + std::to_string(k) + "/m" +
             std::to_string(m))
                .c_str(),
            [k, m, failsafe](benchmark::State& s) { BM_Cycle(s, k, m, failsafe); })
            ->Unit(benchmark::kMillisecond);
      }
    }
  }
}

const int kRegistered = (Register(), 0);

}  // namespace
}  // namespace ddp::planner
