#pragma once

// Pixel queries for the render tests: where pixels of a kind lie, which pixels two images do
// not share, whether a pixel has a colour within a tolerance. Rows top-down, as in Image.

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "twin/render/image.h"

namespace ddp::twin::render::testing {

// the bounding box [x0, x1) x [y0, y1) of some pixels, and how many they are (0: no box)
struct Box {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int count = 0;
};

// the box of the pixels (x, y) for which match(x, y) holds
template <typename Match>
Box BoxWhere(int width, int height, Match match) {
  Box box{width, height, 0, 0, 0};
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (!match(x, y)) continue;
      box.x0 = std::min(box.x0, x);
      box.y0 = std::min(box.y0, y);
      box.x1 = std::max(box.x1, x + 1);
      box.y1 = std::max(box.y1, y + 1);
      ++box.count;
    }
  }
  return box.count == 0 ? Box{} : box;
}

// the box of the pixels whose colour satisfies match(const std::uint8_t* rgb)
template <typename Match>
Box BoxOf(const Image& image, Match match) {
  return BoxWhere(image.width, image.height, [&](int x, int y) { return match(image.At(x, y)); });
}

// the box of the pixels in which two images of one size differ
inline Box ChangedBox(const Image& a, const Image& b) {
  return BoxWhere(a.width, a.height,
                  [&](int x, int y) { return std::memcmp(a.At(x, y), b.At(x, y), 3) != 0; });
}

// how many pixels of [x0, x1) x [y0, y1) differ between two images of one size
inline int ChangedPixels(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(y1, a.height); ++y) {
    for (int x = std::max(0, x0); x < std::min(x1, a.width); ++x) {
      n += std::memcmp(a.At(x, y), b.At(x, y), 3) != 0;
    }
  }
  return n;
}

// whether pixel p is (r, g, b) within tol in every channel
inline bool Near(const std::uint8_t* p, int r, int g, int b, int tol = 2) {
  return std::abs(p[0] - r) <= tol && std::abs(p[1] - g) <= tol && std::abs(p[2] - b) <= tol;
}

}  // namespace ddp::twin::render::testing
