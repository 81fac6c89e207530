#pragma once

/// @file
/// World-space overlay lines (predicted paths, the ego plan) appended to a MuJoCo scene after
/// mjv_updateScene, so they are drawn with the scene's depth test. One mjGEOM_LINE connector
/// per segment: about 20× cheaper than capsules at MuJoCo's default tessellation.

#include <mujoco/mujoco.h>

#include <vector>

#include "twin/render/overlay_frame.h"

namespace ddp::twin::render {

/// Appends one line geom per polyline segment, widths multiplied by width_scale; returns how
/// many segments did not fit in scene->maxgeom (they are dropped, the scene stays valid).
int AppendPolylines(const std::vector<Polyline>& lines, float width_scale, mjvScene* scene);

}  // namespace ddp::twin::render
