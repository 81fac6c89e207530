#include "twin/render/text_layer.h"

#include <algorithm>

namespace ddp::twin::render {

int TextPixels(int height) { return std::max(10, height / 32); }

void DrawLabels(const std::vector<TextLabel>& labels, Fonts* fonts, Image* image) {
  for (const TextLabel& l : labels) {
    Font& font = l.mono ? fonts->mono : fonts->sans;
    int x = l.x;
    if (l.align != Align::kLeft) {
      const int w = font.Width(l.text, l.px);
      x -= l.align == Align::kCentre ? w / 2 : w;
    }
    font.Draw(l.text, x, l.y, l.px, l.colour, image);
  }
}

}  // namespace ddp::twin::render
