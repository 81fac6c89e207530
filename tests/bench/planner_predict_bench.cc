// predict/cycle: one planning cycle's prediction for the agents of five_agents.yaml — each
// belief's update (tracker, likelihood, re-anchoring, gate), every future's uncertainty band
// swept into ST obstacles, and the joint reveal time — what the stack adds to the planner's
// solve every cycle.
#include <benchmark/benchmark.h>

#include <vector>

#include "planner/predict/prediction.h"
#include "planner/stack/problem_assembly.h"

namespace ddp::planner {
namespace {

AgentMotion Motion(std::vector<Point2> route, SpeedProfile speed) {
  return AgentMotion(Path(std::move(route)), std::move(speed));
}

std::vector<AgentBelief> FiveAgents() {
  PredictionParams params;
  params.observation_noise = 0.02;
  std::vector<AgentBelief> b;
  b.emplace_back(
      "ped",
      std::vector<Hypothesis>{
          {"walks_on", 0.8,
           Motion({{7.0, -0.85}, {4.8, -0.85}, {-12.0, -0.85}}, SpeedProfile::Constant(0.45))},
          {"crosses", 0.2,
           Motion({{7.0, -0.85}, {4.8, -0.85}, {4.8, 2.0}},
                  SpeedProfile::Piecewise({{6.75, 0.45}, {6.85, 0.0}, {9.8, 0.0}, {9.9, 0.45}}))}},
      params);
  b.emplace_back(
      "oncoming",
      std::vector<Hypothesis>{
          {"waits_behind", 0.7,
           Motion({{18.0, 0.3}, {10.0, 0.3}}, SpeedProfile::Piecewise({{4.6, 1.5}, {5.0, 0.0}}))},
          {"overtakes", 0.3,
           Motion({{18.0, 0.3}, {10.6, 0.3}, {9.8, -0.05}, {8.2, -0.05}, {7.4, 0.3}, {-15.0, 0.3}},
                  SpeedProfile::Constant(1.5))}},
      params);
  b.emplace_back(
      "parked",
      std::vector<Hypothesis>{
          {"parked", 1.0, Motion({{9.0, 0.3}, {8.0, 0.3}}, SpeedProfile::Constant(0.0))}},
      params);
  b.emplace_back(
      "lead",
      std::vector<Hypothesis>{
          {"drives_on", 1.0, Motion({{-3.0, -0.3}, {40.0, -0.3}}, SpeedProfile::Constant(2.5))}},
      params);
  b.emplace_back(
      "early",
      std::vector<Hypothesis>{
          {"passes", 1.0, Motion({{4.0, 0.3}, {-40.0, 0.3}}, SpeedProfile::Constant(2.0))}},
      params);
  return b;
}

void Observe(std::vector<AgentBelief>* beliefs, double t) {
  for (AgentBelief& b : *beliefs) {
    const Pose2 p = b.hypotheses().back().motion.PoseAt(t);
    b.Update({t, p.x, p.y, 0.0});
  }
}

void BM_PredictCycle(benchmark::State& state) {
  const Path ego_path({{-10.0, -0.3}, {30.0, -0.3}});
  const Footprint ego{0.5, 0.3, 0.15};
  std::vector<AgentBelief> warm = FiveAgents();
  for (int k = 0; k <= 30; ++k) Observe(&warm, 0.1 * k);  // 3 s of observations
  const std::vector<Footprint> footprints = {
      {0.3, 0.3, 0.0}, {0.58, 0.31, 0.0}, {0.58, 0.31, 0.0}, {0.58, 0.31, 0.0}, {0.58, 0.31, 0.0}};
  const std::vector<double> margins = {0.25, 0.1, 0.1, 0.1, 0.1};
  const Horizon horizon{0.1, 50};
  for (auto _ : state) {
    std::vector<AgentBelief> beliefs = warm;
    Observe(&beliefs, 3.1);
    const HypothesisObstacles obs =
        PredictObstacles(beliefs, footprints, margins, ego_path, ego, 3.1, horizon);
    benchmark::DoNotOptimize(obs.data());
    benchmark::DoNotOptimize(JointRevealTime(beliefs, 3.1, horizon));
  }
}
BENCHMARK(BM_PredictCycle)->Name("predict/cycle/five_agents")->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace ddp::planner
