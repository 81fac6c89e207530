#pragma once

/// @file
/// An RGB image in memory: 8 bits per channel, rows top-down (the order PNG and ffmpeg's
/// rawvideo expect; SceneRenderer flips MuJoCo's bottom-up read-back into it).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "twin/render/overlay_frame.h"

namespace ddp::twin::render {

/// Width × height RGB pixels, row-major from the top-left corner.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< 3 · width · height bytes

  Image() = default;
  /// A width × height image filled with one colour.
  Image(int w, int h, std::uint8_t r = 0, std::uint8_t g = 0, std::uint8_t b = 0);

  /// The three bytes of pixel (x, y), y counted from the top.
  std::uint8_t* At(int x, int y) { return rgb.data() + 3 * (static_cast<size_t>(y) * width + x); }
  const std::uint8_t* At(int x, int y) const {
    return rgb.data() + 3 * (static_cast<size_t>(y) * width + x);
  }
};

/// Copies `src` into `dst` with its top-left corner at (x, y), clipped to dst.
void Blit(const Image& src, int x, int y, Image* dst);

/// Blends colour (at its alpha) over the w × h rectangle with top-left corner (x, y), clipped.
void FillRect(int x, int y, int w, int h, const Rgba& colour, Image* image);

/// `src` shrunk by an integer factor (box filter); factor 1 copies.
Image Downscale(const Image& src, int factor);

}  // namespace ddp::twin::render
