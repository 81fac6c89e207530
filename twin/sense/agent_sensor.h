#pragma once

/// @file
/// What the twin's perception reports of the agents: each agent's pose, with seeded Gaussian
/// position noise (the scenario's observation_noise). The autonomy stack gets only this.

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

  /// One observation of every agent at the world's current time, in agent order. Draws two
  /// normal samples per agent (x, then y) when there is noise, so a seed fixes the run. The
  /// speed is the sensor's own estimate: the distance the agent's true position moved since
  /// this sensor's previous observation over the time between (0 at the first), as a tracker
  /// that differentiates positions reports it.
  std::vector<std::optional<planner::AgentObservation>> ObserveAll(const World& world);

 private:
  ObservationNoise noise_;
  std::mt19937_64 rng_;
  std::vector<planner::Pose2> last_pose_;
  double last_time_ = 0.0;
};

}  // namespace ddp::twin
