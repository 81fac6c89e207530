#pragma once

/// @file
/// A small speed-over-time plot: the ego's speed over the last few seconds up to the frame
/// time, so braking and its timing read at a glance.

#include <mujoco/mujoco.h>

#include <memory>
#include <vector>

#include "twin/render/overlay_frame.h"
#include "twin/render/text_layer.h"

namespace ddp::twin::render {

/// Draws SpeedTrace data with mjr_figure. Owns its figure; not copyable.
class SpeedTracePainter final {
 public:
  SpeedTracePainter();
  ~SpeedTracePainter();
  SpeedTracePainter(const SpeedTracePainter&) = delete;
  SpeedTracePainter& operator=(const SpeedTracePainter&) = delete;

  /// Draws the samples with t <= now inside [now - window, now] into viewport; nothing with
  /// fewer than two samples; its labels go to `labels` (a frame_height tall image).
  void Draw(const SpeedTrace& trace, double now, mjrRect viewport, int frame_height,
            const mjrContext* context, std::vector<TextLabel>* labels);

 private:
  std::unique_ptr<mjvFigure> figure_;
  std::vector<double> t_, v_;  // the visible samples (reused)
};

}  // namespace ddp::twin::render
