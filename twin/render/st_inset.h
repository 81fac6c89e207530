#pragma once

/// @file
/// The ST inset: arc length s over time t of the current plan. Each future's obstacles are
/// filled translucent bands in its colour, the trunk and every branch are lines, and the
/// decision time (white) and reveal time (magenta) are vertical lines: what the delayed
/// decision is, in one picture.

#include <mujoco/mujoco.h>

#include <memory>
#include <vector>

#include "twin/render/overlay_frame.h"
#include "twin/render/text_layer.h"

namespace ddp::twin::render {

/// Draws StInset data with mjr_figure (twice: background and axes, then the lines over the
/// bands) and mjr_rectangle (the bands). Owns its figure; not copyable.
class StInsetPainter final {
 public:
  StInsetPainter();
  ~StInsetPainter();
  StInsetPainter(const StInsetPainter&) = delete;
  StInsetPainter& operator=(const StInsetPainter&) = delete;

  /// Draws `inset` into `viewport` (pixels of the current buffer, a frame_height tall
  /// image); nothing if it is empty. Its title, axis labels, ticks and the futures' legend
  /// go to `labels`, for the read-back image.
  void Draw(const StInset& inset, mjrRect viewport, int frame_height, Fonts* fonts,
            const mjrContext* context, std::vector<TextLabel>* labels);

 private:
  std::unique_ptr<mjvFigure> figure_;
};

}  // namespace ddp::twin::render
