#pragma once

/// @file
/// A planar pose: where an agent or the ego is and which way it faces (map frame).

namespace ddp::planner {

/// A planar pose.
struct Pose2 {
  double x = 0.0;        ///< m
  double y = 0.0;        ///< m
  double heading = 0.0;  ///< rad, counter-clockwise from +x
};

}  // namespace ddp::planner
