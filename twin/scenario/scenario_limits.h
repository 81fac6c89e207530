#pragma once

/// @file
/// The ranges a scenario's values may take, checked as each field is parsed
/// (twin/scenario/scenario.cc, counts before their elements are read): sizes that bound the
/// run's time and memory (agents, futures, joint futures, duration, points) and physical
/// ranges for a 1/10-scale car that keep MuJoCo's physics meaningful (sizes, speeds,
/// coordinates, noise). Each is about ten times the largest value of a shipped scenario
/// (models/scenarios; five_agents is the largest) or a physical bound of the car,
/// whichever is tighter; models/scenarios/README.md lists them. The ego's limits and weights
/// are checked by the planner's own validation (planner/core/problem_validation.h). A value outside
/// its range is an InputError naming the field and the limit: "f.yaml: agents[0].size[1]: must lie
/// in [0.02, 6] m (scenario limit), got 1e+20".

#include <cstddef>

#include "planner/core/input_limits.h"
#include "planner/stack/stack_rates.h"

namespace ddp::twin {

/// The limits, one place. Counts bound time and memory; ranges keep the physics sane.
namespace scenario_limits {

/// The most ST bands one agent's future puts on one cycle's problem: one per run of
/// consecutive horizon samples its footprint blocks, at most ⌈(N+1)/2⌉ over the N+1 samples
/// of the loop's horizon (planner::StackRates, which EpisodeOptions runs: 5 s at 10 Hz, 51
/// samples, 26 bands). Every cycle's problem must pass the planner's limits, or the run
/// would stop mid-way on a planner field path.
inline constexpr std::size_t kMaxBandsPerAgentFuture =
    (static_cast<std::size_t>(planner::StackRates{}.HorizonSteps()) + 2) / 2;
static_assert(kMaxBandsPerAgentFuture == 26, "the limits below are documented for 26");
/// Agents in one scenario (five_agents has 5). Each is a MuJoCo body and a belief per cycle;
/// one joint future carries at most kMaxAgents × 26 = 832 obstacles, within
/// planner::kMaxObstaclesPerFuture.
inline constexpr std::size_t kMaxAgents = 32;
static_assert(kMaxAgents * kMaxBandsPerAgentFuture <=
              static_cast<std::size_t>(planner::kMaxObstaclesPerFuture));
/// Futures (hypotheses) of one agent (shipped: 2).
inline constexpr std::size_t kMaxFuturesPerAgent = 8;
/// Joint futures: the product of the agents' future counts (five_agents has 4). The planner
/// plans every joint future every cycle (README "How a plan is chosen"), so time and memory
/// grow with it: 10 agents of 4 futures (about a million) must be refused, not run. It is the
/// planner's own limit on the futures of a problem, which every cycle's problem must pass.
inline constexpr std::size_t kMaxJointFutures = static_cast<std::size_t>(planner::kMaxFutures);
/// Agents × joint futures: `conservative` merges every joint future's obstacles into one, so
/// the problem holds up to agents × joint futures × 26 of them, within
/// planner::kMaxObstaclesTotal (five_agents: 5 × 4 = 20).
inline constexpr std::size_t kMaxAgentJointFutures =
    static_cast<std::size_t>(planner::kMaxObstaclesTotal) / kMaxBandsPerAgentFuture;
/// An agent's safety margin (m; the defaults are 0.15 for a pedestrian, 0.10 for a car), in
/// the scenario or from --margin: a few metres is already a very cautious car; far beyond,
/// the inflated footprint no longer fits the planner's coordinate range (--margin 1e13
/// stopped the run on "futures[0].obstacles[0].samples[0].s_lo: must be within ±1e+12").
inline constexpr double kMaxMargin = 5.0;
/// Simulated seconds of a run (shipped: up to 22 s); 300 s is 15 000 tracking ticks.
inline constexpr double kMaxDuration = 300.0;
/// Points of one path (ego or agent future; shipped: up to 6).
inline constexpr std::size_t kMaxPathPoints = 1000;
/// Knots of one speed profile (shipped: up to 3).
inline constexpr std::size_t kMaxSpeedKnots = 1000;
/// |x| and |y| of every path point (m): the shipped scenes span about ±60 m.
inline constexpr double kMaxCoordinate = 1000.0;
/// Length and width of an agent (m): shipped 0.3 (pedestrian) to 0.58 (car). Larger boxes
/// make MuJoCo's box-box collision search run on (an agent 1e20 m wide never finishes a step).
inline constexpr double kMinAgentSize = 0.02;
inline constexpr double kMaxAgentSize = 6.0;
/// An agent's scripted speed (m/s; shipped up to 1.5). Agents are kinematic (mocap) bodies;
/// faster ones jump through the car between physics steps.
inline constexpr double kMaxAgentSpeed = 15.0;
/// Times of speed knots (s), |t|.
inline constexpr double kMaxKnotTime = 3600.0;
/// The ego's initial speed (m/s; shipped 2.5): twice the car's top speed (ERPM limit 23250,
/// about 5 m/s, models/car.yaml). Far beyond it the wheels' spin per step breaks the
/// contact model (1e6 m/s ends in a NaN state).
inline constexpr double kMaxEgoSpeed = 10.0;
/// Standard deviations of observation and localisation noise: position (m), heading (rad).
inline constexpr double kMaxPositionNoise = 1.0;
inline constexpr double kMaxHeadingNoise = 3.14159265358979323846;
/// Localisation fixes per second (the physics runs at 500 Hz) and their latency (s).
inline constexpr double kMaxLocalisationRate = 1000.0;
inline constexpr double kMaxLocalisationLatency = 10.0;

}  // namespace scenario_limits

}  // namespace ddp::twin
