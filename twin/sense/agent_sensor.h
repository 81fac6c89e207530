#pragma once

/// @file
/// What the twin's perception reports of the agents: each agent's position and heading, with
/// seeded Gaussian noise (the scenario's observation_noise: position per coordinate, heading),
/// and a speed differenced from those reported positions. The autonomy stack gets only this.

#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "planner/predict/prediction.h"
#include "twin/scenario/scenario.h"
#include "twin/world/world.h"

namespace ddp::twin {

class AgentSensor final {
 public:
  AgentSensor(const ObservationNoise& noise, std::uint64_t seed);

  /// One observation of every agent at the world's current time, in agent order. Draws, per
  /// agent, two normal samples (x, then y) when there is position noise and one (heading,
  /// wrapped to [−π, π]) when there is heading noise, so a seed fixes the run. The speed is
  /// the sensor's own estimate: the distance between this and the previous *reported*
  /// (noisy) positions over the time between (0 at the first) — what a sensor that
  /// differentiates its positions reports, noise included.
  std::vector<std::optional<planner::AgentObservation>> ObserveAll(const World& world);

 private:
  ObservationNoise noise_;
  std::mt19937_64 rng_;
  struct Reported {
    double x;
    double y;
  };
  std::vector<Reported> last_;
  double last_time_ = 0.0;
};

}  // namespace ddp::twin
