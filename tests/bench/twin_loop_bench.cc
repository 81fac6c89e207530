// How fast the twin runs: a full closed-loop episode with the planner in the loop, in
// simulated seconds per wall second (twin/<scenario>/<planner>), and raw MuJoCo steps of the
// car alone (physics/steps).
//   build/bin/twin_bench [--benchmark_filter=twin/]

#include <benchmark/benchmark.h>

#include <chrono>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>

#include "planner/core/planning_problem.h"
#include "twin/episode/episode.h"
#include "twin/io/model_paths.h"
#include "twin/scenario/scenario.h"
#include "twin/world/world.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;

// The shipped scenario the README's real-time factor is quoted for.
Scenario CrossingScenario() {
  const fs::path models = ModelsDir();
  return LoadScenario(models / "scenarios" / "pedestrian_may_cross.yaml", models);
}

void BM_Episode(benchmark::State& state, const Scenario& scenario, planner::PlannerKind planner) {
  const fs::path models = ModelsDir();
  EpisodeOptions opt;
  opt.planner = planner;
  double sim_s = 0.0, wall_s = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const RunMetrics m = RunEpisode(scenario, models, opt);
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    sim_s += m.sim_time_s;
    benchmark::DoNotOptimize(m.progress_m);
  }
  state.counters["sim_per_wall"] = sim_s / wall_s;
  state.counters["sim_time_s"] = benchmark::Counter(sim_s, benchmark::Counter::kAvgIterations);
}

// Registers twin/<scenario>/<planner> once, before benchmark_main parses the flags.
[[maybe_unused]] const bool kEpisodesRegistered = [] {
  static std::optional<Scenario> scenario;  // lives as long as the benchmarks that use it
  std::string error;
  try {
    scenario = CrossingScenario();
  } catch (const std::exception& e) {
    error = e.what();
  }
  for (planner::PlannerKind k : {planner::PlannerKind::kMulti, planner::PlannerKind::kMostLikely,
                                 planner::PlannerKind::kConservative}) {
    const std::string name =
        "twin/" + (error.empty() ? scenario->name : "scenario") + "/" + planner::ToString(k);
    if (!error.empty()) {
      benchmark::RegisterBenchmark(name.c_str(), [error](benchmark::State& state) {
        for (auto _ : state) state.SkipWithError(error.c_str());
      });
      continue;
    }
    benchmark::RegisterBenchmark(name.c_str(), [k](benchmark::State& state) {
      BM_Episode(state, *scenario, k);
    })->Unit(benchmark::kMillisecond);
  }
  return true;
}();

// Raw physics of the car on the street, no planner: targets held, 1 step per iteration.
void BM_PhysicsSteps(benchmark::State& state) {
  const fs::path models = ModelsDir();
  World world(models, models / "scenes" / "street.xml", {});
  const planner::Pose2 start{0.0, -0.3, 0.0};
  world.Reset(start, 1.5);
  int since_reset = 0;
  const auto begin = std::chrono::steady_clock::now();
  for (auto _ : state) {
    if (++since_reset == 10000) {  // 10 s at 1.5 m/s: stay on the street
      world.Reset(start, 1.5);
          since_reset = 0;
    }
    benchmark::DoNotOptimize(world.Step(1));
  }
  // per wall second (benchmark's own rates are per CPU second)
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  const double steps = static_cast<double>(state.iterations());
  state.counters["steps_per_s"] = steps / wall_s;
  state.counters["sim_per_wall"] = steps * world.timestep() / wall_s;
}
BENCHMARK(BM_PhysicsSteps)->Name("physics/steps");

}  // namespace
}  // namespace ddp::twin
