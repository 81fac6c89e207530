#pragma once

/// @file
/// Motion of an agent along a route at a speed profile: the twin's script for the truth
/// and the prediction's hypothesis for each possible future. It stops at the route's end.

#include <utility>

#include "planner/geometry/path.h"
#include "planner/geometry/pose2.h"
#include "planner/geometry/speed_profile.h"

namespace ddp::planner {

/// An agent that starts at the route's first point at t = 0 and follows it.
class AgentMotion final {
 public:
  AgentMotion(Path route, SpeedProfile speed)
      : route_(std::move(route)), speed_(std::move(speed)) {}

  /// Arc length along the route at time t ≥ 0 (held at the route's end: the agent stops).
  double ArcAt(double t) const;
  /// Pose at time t; the heading is the route's tangent at that arc length.
  Pose2 PoseAt(double t) const;
  /// Speed along the route at time t (zero once the end is reached).
  double SpeedAt(double t) const;
  /// Pose at arc length s along the route (clamped to the route).
  Pose2 PoseAtArc(double s) const;

  const Path& route() const { return route_; }
  const SpeedProfile& speed() const { return speed_; }

 private:
  Path route_;
  SpeedProfile speed_;
};

}  // namespace ddp::planner
