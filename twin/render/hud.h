#pragma once

/// @file
/// The head-up display: one compact translucent block top-left (planner and the plan status
/// as a badge, time and speed, t_d and reveal, any notes, then a legend of the futures with
/// their posteriors in their colours), text sized with the frame height (TextPixels), drawn
/// with FreeType onto the read-back frame. A fallback plan gets an amber badge, an emergency
/// stop a red badge and a red frame round the picture, so they stand out in a thumbnail.

#include <vector>

#include "twin/render/image.h"
#include "twin/render/overlay_frame.h"
#include "twin/render/text.h"

namespace ddp::twin::render {

/// Legend rows the HUD shows at most; more futures end in a "+N more" row.
inline constexpr int kHudLegendRows = 4;

/// Draws the HUD for sim time t into `image` (the whole frame); `futures` are the plan's
/// futures (the ST inset's), in their colours, the followed one (hud.followed_future) marked.
void DrawHud(const HudFields& hud, const std::vector<StFuture>& futures, double t, Fonts* fonts,
             Image* image);

}  // namespace ddp::twin::render
