#pragma once

/// @file
/// What the twin's localisation reports of the ego (the car's equivalent: a motion-capture
/// system or a lidar localiser): the true rear-axle pose, at its own rate, with seeded Gaussian
/// noise, delivered `latency` seconds after it was taken. The stack fuses the fixes with wheel
/// odometry (planner/stack/ego_estimator.h), so it never plans from physics truth unless a
/// scenario asks for perfect localisation.

#include <cstdint>
#include <deque>
#include <optional>
#include <random>

#include "planner/stack/ego_estimator.h"
#include "twin/scenario/localisation_settings.h"

namespace ddp::twin {

class LocalisationSensor final {
 public:
  LocalisationSensor(const LocalisationSettings& settings, std::uint64_t seed);

  /// Records the true pose at `now` (call every tick, times increasing) and returns the fix
  /// delivered at `now`, if one is due: taken at now − latency (the recorded pose nearest
  /// that time), with noise.
  std::optional<planner::LocalisationFix> Observe(double now, const planner::Pose2& truth);

 private:
  LocalisationSettings settings_;
  std::mt19937_64 rng_;
  std::deque<planner::LocalisationFix> history_;  // true poses, newest last
  double next_fix_ = 0.0;                         // measurement time of the next fix
};

}  // namespace ddp::twin
