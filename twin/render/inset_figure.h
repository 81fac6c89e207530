#pragma once

/// @file
/// Helpers for the 2D insets drawn with mjr_figure: a heap-allocated, consistently styled
/// mjvFigure (the struct is about 830 KB: never on the stack) and line filling with the
/// figure's point limit respected.

#include <mujoco/mujoco.h>

#include <memory>
#include <vector>

#include "twin/render/overlay_frame.h"

namespace ddp::twin::render {

/// A default figure with the insets' style: dark translucent background, light text.
std::unique_ptr<mjvFigure> MakeInsetFigure();

/// Disables every line (keeps style and titles).
void ClearLines(mjvFigure* figure);

/// Adds a line through (x[i], y[i]) in colour, thinned evenly to mjMAXLINEPNT points; returns
/// its index, or -1 when the figure already holds mjMAXLINE lines or x has < 2 points.
int AddLine(const std::vector<double>& x, const std::vector<double>& y, const Rgba& colour,
            mjvFigure* figure);

/// Maps data coordinates to pixels with the axes mjr_figure last drew (its outputs).
struct FigureAxes {
  int x_pixel[2], y_pixel[2];
  float x_data[2], y_data[2];
  explicit FigureAxes(const mjvFigure& f);
  double X(double x) const;
  double Y(double y) const;
};

}  // namespace ddp::twin::render
