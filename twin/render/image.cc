#include "twin/render/image.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

namespace ddp::twin::render {

Image::Image(int w, int h, std::uint8_t r, std::uint8_t g, std::uint8_t b)
    : width(w), height(h), rgb(3 * static_cast<size_t>(w) * h) {
  for (size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = r;
    rgb[i + 1] = g;
    rgb[i + 2] = b;
  }
}

void Blit(const Image& src, int x, int y, Image* dst) {
  const int x0 = std::max(0, x), x1 = std::min(dst->width, x + src.width);
  if (x1 <= x0) return;
  for (int row = std::max(0, y); row < std::min(dst->height, y + src.height); ++row) {
    std::memcpy(dst->At(x0, row), src.At(x0 - x, row - y), 3 * static_cast<size_t>(x1 - x0));
  }
}

void FillRect(int x, int y, int w, int h, const Rgba& colour, Image* image) {
  const float a = std::clamp(colour.a, 0.0f, 1.0f);
  const float ink[3] = {255.0f * colour.r, 255.0f * colour.g, 255.0f * colour.b};
  const int x0 = std::max(0, x), x1 = std::min(image->width, x + w);
  for (int row = std::max(0, y); row < std::min(image->height, y + h); ++row) {
    for (int col = x0; col < x1; ++col) {
      std::uint8_t* p = image->At(col, row);
      for (int k = 0; k < 3; ++k) {
        p[k] = static_cast<std::uint8_t>(std::lround(a * ink[k] + (1.0f - a) * p[k]));
      }
    }
  }
}

Image Downscale(const Image& src, int factor) {
  if (factor < 1) throw std::invalid_argument("Downscale: factor must be >= 1");
  if (factor == 1) return src;
  Image out(src.width / factor, src.height / factor);
  const int area = factor * factor;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      int sum[3] = {0, 0, 0};
      for (int dy = 0; dy < factor; ++dy) {
        const std::uint8_t* p = src.At(x * factor, y * factor + dy);
        for (int dx = 0; dx < factor; ++dx, p += 3) {
          sum[0] += p[0];
          sum[1] += p[1];
          sum[2] += p[2];
        }
      }
      std::uint8_t* q = out.At(x, y);
      for (int c = 0; c < 3; ++c) q[c] = static_cast<std::uint8_t>((sum[c] + area / 2) / area);
    }
  }
  return out;
}

}  // namespace ddp::twin::render
