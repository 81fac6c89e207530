#include "twin/agent_sensor.h"

namespace ddp::twin {

AgentSensor::AgentSensor(const ObservationNoise& noise, std::uint64_t seed)
    : noise_(noise), rng_(seed) {}

std::vector<std::optional<planner::AgentObservation>> AgentSensor::ObserveAll(const World& world) {
  std::vector<std::optional<planner::AgentObservation>> out;
  const double t = world.time();
  for (int i = 0; i < world.agent_count(); ++i) {
    const planner::Pose2 pose = world.AgentPose(i);
    planner::AgentObservation o{t, pose.x, pose.y, 0.0};
    if (noise_.position > 0) {
      std::normal_distribution<double> n(0.0, noise_.position);
      o.x += n(rng_);
      o.y += n(rng_);
    }
    out.push_back(o);
  }
  return out;
}

}  // namespace ddp::twin
