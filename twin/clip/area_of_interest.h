#pragma once

/// @file
/// What a top camera frames from the first frame: the ego's path from its start to the goal
/// and every agent's scripted motion under each of its futures over the scenario's duration
/// (where it can be while the run lasts, whichever future is true), as one bounding box with
/// a margin. A run's own motion stays inside it: the ego drives its path, the agents follow
/// one of their futures.

#include <array>

#include "twin/render/clip_recorder.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {

/// The box {x_min, y_min, x_max, y_max} (m) round the ego path's points on [0, goal] and the
/// agents' poses at 0.1 s steps over [0, duration] of every future, widened by margin_m.
std::array<double, 4> AreaOfInterest(const Scenario& scenario, double margin_m = 1.0);

/// Sets the top camera's area (render::CameraParams::top_area) of `clip` to the scenario's
/// AreaOfInterest; the other cameras do not use it.
void FrameScenario(const Scenario& scenario, render::ClipOptions* clip);

}  // namespace ddp::twin
