#include "twin/render/overlay_frame.h"

#include <algorithm>
#include <array>

namespace ddp::twin::render {

Rgba PaletteColour(int i) {
  // distinct on grass, asphalt and sky; no blue (the ego is blue)
  static constexpr std::array<Rgba, 8> kPalette = {{
      {1.00f, 0.80f, 0.10f, 1.0f},  // amber
      {0.95f, 0.25f, 0.60f, 1.0f},  // magenta
      {0.10f, 0.90f, 0.80f, 1.0f},  // cyan
      {1.00f, 0.45f, 0.10f, 1.0f},  // orange
      {0.70f, 0.95f, 0.20f, 1.0f},  // lime
      {0.75f, 0.45f, 1.00f, 1.0f},  // violet
      {1.00f, 1.00f, 1.00f, 1.0f},  // white
      {0.60f, 0.30f, 0.15f, 1.0f},  // brown
  }};
  const int n = static_cast<int>(kPalette.size());
  return kPalette[((i % n) + n) % n];
}

Rgba WithProbability(const Rgba& base, double p) {
  const float w = static_cast<float>(0.25 + 0.75 * std::clamp(p, 0.0, 1.0));
  constexpr float kGrey = 0.55f;
  return {kGrey + w * (base.r - kGrey), kGrey + w * (base.g - kGrey), kGrey + w * (base.b - kGrey),
          base.a * (0.4f + 0.6f * w)};
}

}  // namespace ddp::twin::render
