#pragma once

/// @file
/// Labels collected while a frame is drawn with GL (inset titles, ticks, legends) and drawn
/// with FreeType onto the read-back image, so every text of a frame comes from one font
/// library and scales with the frame height.

#include <string>
#include <vector>

#include "twin/render/image.h"
#include "twin/render/overlay_frame.h"
#include "twin/render/text.h"

namespace ddp::twin::render {

/// Text pixel size for a frame `height` pixels tall: 1/32 of it (15 px at 480 rows, 22 at
/// 720), never under 10 px, so a 320 × 240 frame stays readable.
int TextPixels(int height);

/// Where a label's x lies on it.
enum class Align { kLeft, kCentre, kRight };

/// One line of text; (x, y) in image pixels from the top-left, y the top of its line box.
struct TextLabel {
  std::string text;
  int x = 0, y = 0;
  int px = 12;
  Rgba colour;
  Align align = Align::kLeft;
  bool mono = false;  ///< DejaVu Sans Mono (numbers), else DejaVu Sans
};

/// Draws each label in order onto the image.
void DrawLabels(const std::vector<TextLabel>& labels, Fonts* fonts, Image* image);

}  // namespace ddp::twin::render
