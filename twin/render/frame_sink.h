#pragma once

/// @file
/// Where rendered frames go: an MP4 encoder, a directory of PNGs, or anything else that takes
/// top-down RGB images of one size in order.

#include "twin/render/image.h"

namespace ddp::twin::render {

/// Takes frames in order; Close finishes the output (and may throw), the destructor of an
/// unclosed sink abandons it (no partial output is left under the target's name).
class FrameSink {
 public:
  virtual ~FrameSink() = default;
  /// Appends one frame; every frame has the size of the first.
  virtual void Write(const Image& frame) = 0;
  /// Finishes the output; no Write after it.
  virtual void Close() = 0;
};

}  // namespace ddp::twin::render
