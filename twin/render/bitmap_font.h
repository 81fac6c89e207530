#pragma once

/// @file
/// A 5×7 pixel font for labels on images made without GL (contact sheets): upper-case
/// letters, digits and common punctuation; lower case prints as upper case, anything else
/// as '?'.

#include <cstdint>
#include <string_view>

#include "twin/render/image.h"

namespace ddp::twin::render {

/// Pixel width of text at an integer scale (6 · scale per character less the last gap).
int TextWidth(std::string_view text, int scale);
/// Pixel height of a line at an integer scale.
inline int TextHeight(int scale) { return 7 * scale; }

/// Draws text with its top-left corner at (x, y), clipped to the image.
void DrawText(std::string_view text, int x, int y, int scale, const std::uint8_t rgb[3],
              Image* image);

}  // namespace ddp::twin::render
