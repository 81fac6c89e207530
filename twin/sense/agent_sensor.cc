#include "twin/sense/agent_sensor.h"

#include <cmath>

namespace ddp::twin {

AgentSensor::AgentSensor(const ObservationNoise& noise, std::uint64_t seed)
    : noise_(noise), rng_(seed) {}

std::vector<std::optional<planner::AgentObservation>> AgentSensor::ObserveAll(const World& world) {
  std::vector<std::optional<planner::AgentObservation>> out;
  const double t = world.time();
  const bool have_last = static_cast<int>(last_.size()) == world.agent_count() && t > last_time_;
  for (int i = 0; i < world.agent_count(); ++i) {
    const planner::Pose2 pose = world.AgentPose(i);
    planner::AgentObservation o{t, pose.x, pose.y, 0.0, pose.heading};
    if (noise_.position > 0) {
      std::normal_distribution<double> n(0.0, noise_.position);
      o.x += n(rng_);
      o.y += n(rng_);
    }
    if (noise_.heading > 0) {
      std::normal_distribution<double> n(0.0, noise_.heading);
      o.heading = std::remainder(*o.heading + n(rng_), 2.0 * M_PI);
    }
    // what a sensor can difference: its own reported (noisy) positions, never the truth
    if (have_last) o.speed = std::hypot(o.x - last_[i].x, o.y - last_[i].y) / (t - last_time_);
    out.push_back(o);
  }
  last_.clear();
  for (const std::optional<planner::AgentObservation>& o : out) last_.push_back({o->x, o->y});
  last_time_ = t;
  return out;
}

}  // namespace ddp::twin
