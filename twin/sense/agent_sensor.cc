#include "twin/sense/agent_sensor.h"

#include <cmath>

namespace ddp::twin {

AgentSensor::AgentSensor(const ObservationNoise& noise, std::uint64_t seed)
    : noise_(noise), rng_(seed) {}

std::vector<std::optional<planner::AgentObservation>> AgentSensor::ObserveAll(const World& world) {
  std::vector<std::optional<planner::AgentObservation>> out;
  const double t = world.time();
  for (int i = 0; i < world.agent_count(); ++i) {
    const planner::Pose2 pose = world.AgentPose(i);
    double speed = 0.0;
    if (static_cast<int>(last_pose_.size()) == world.agent_count() && t > last_time_) {
      speed = std::hypot(pose.x - last_pose_[i].x, pose.y - last_pose_[i].y) / (t - last_time_);
    }
    planner::AgentObservation o{t, pose.x, pose.y, speed};
    if (noise_.position > 0) {
      std::normal_distribution<double> n(0.0, noise_.position);
      o.x += n(rng_);
      o.y += n(rng_);
    }
    out.push_back(o);
  }
  last_pose_.clear();
  for (int i = 0; i < world.agent_count(); ++i) last_pose_.push_back(world.AgentPose(i));
  last_time_ = t;
  return out;
}

}  // namespace ddp::twin
