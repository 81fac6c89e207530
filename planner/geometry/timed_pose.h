#pragma once

/// @file
/// A pose at a time: one sample of a predicted agent trajectory (time relative to "now").

#include "planner/geometry/pose2.h"

namespace ddp::planner {

/// An agent's pose at time t (s from the planning instant; FORMATS.md §1 convention).
struct TimedPose {
  double t = 0;
  Pose2 pose;
};

}  // namespace ddp::planner
