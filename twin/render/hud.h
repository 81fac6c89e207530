#pragma once

/// @file
/// The head-up display: labelled text fields top-left, the plan status as a badge top-right.
/// A fallback plan gets an amber badge, an emergency stop a red badge and a red frame round
/// the picture, so they stand out in a clip and in a contact-sheet thumbnail.

#include <mujoco/mujoco.h>

#include "twin/render/overlay_frame.h"

namespace ddp::twin::render {

/// Draws the HUD for sim time t over `viewport` (the whole frame) of the current buffer.
void DrawHud(const HudFields& hud, double t, mjrRect viewport, const mjrContext* context);

}  // namespace ddp::twin::render
