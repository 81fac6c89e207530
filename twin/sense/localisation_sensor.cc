#include "twin/sense/localisation_sensor.h"

#include <cmath>

namespace ddp::twin {

LocalisationSensor::LocalisationSensor(const LocalisationSettings& settings, std::uint64_t seed)
    // its own stream: the agents' observation noise keeps its draws whatever this does
    : settings_(settings), rng_(seed ^ 0x9e3779b97f4a7c15ULL) {}

std::optional<planner::LocalisationFix> LocalisationSensor::Observe(double now,
                                                                    const planner::Pose2& truth) {
  if (settings_.perfect) return planner::LocalisationFix{now, truth};
  history_.push_back({now, truth});
  const double taken = now - settings_.latency_s;
  // keep what a later fix may still need
  while (history_.size() > 1 && history_[1].stamp <= taken) history_.pop_front();
  if (taken + 1e-9 < next_fix_ || taken < 0.0 - 1e-9) return std::nullopt;
  next_fix_ += 1.0 / settings_.rate_hz;
  if (next_fix_ <= taken) next_fix_ = taken + 1.0 / settings_.rate_hz;
  planner::LocalisationFix fix = history_.front();
  if (settings_.position_noise > 0) {
    std::normal_distribution<double> n(0.0, settings_.position_noise);
    fix.pose.x += n(rng_);
    fix.pose.y += n(rng_);
  }
  if (settings_.heading_noise > 0) {
    std::normal_distribution<double> n(0.0, settings_.heading_noise);
    fix.pose.heading += n(rng_);
  }
  return fix;
}

}  // namespace ddp::twin
