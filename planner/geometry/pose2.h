#pragma once

/// @file
/// A planar pose: where an agent or the ego is and which way it faces (map frame).

namespace ddp::planner {

/// A planar pose (m, m, rad).
struct Pose2 {
  double x = 0.0;
  double y = 0.0;
  double heading = 0.0;
};

}  // namespace ddp::planner
