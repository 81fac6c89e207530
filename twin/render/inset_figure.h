#pragma once

/// @file
/// Helpers for the 2D insets drawn with mjr_figure: a heap-allocated, consistently styled
/// mjvFigure (the struct is about 830 KB: never on the stack) and line filling with the
/// figure's point limit respected.

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "twin/render/overlay_frame.h"
#include "twin/render/text_layer.h"

namespace ddp::twin::render {

/// A default figure with the insets' style: no background of its own (InsetFrame draws it),
/// a translucent pane, no text (InsetFrame's labels are FreeType's).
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

/// An inset's box: its translucent background, drawn with mjr_rectangle over the whole
/// viewport, and the figure's plot area inside it, leaving room for the labels (title and
/// legend rows above, x ticks and label below, y ticks left) at text size px.
class InsetFrame final {
 public:
  /// Draws the background; `legend` reserves a row for Legend. frame_height is the image's.
  InsetFrame(mjrRect viewport, int frame_height, bool legend);
  /// Where mjr_figure draws.
  mjrRect plot() const { return plot_; }
  /// The title top-left, the y axis' label right of it, the x axis' label bottom-right, and
  /// the tick values of `figure` (after mjr_figure) in its formats, at the grid lines.
  void Labels(const mjvFigure& figure, const std::string& title, const std::string& ylabel,
              const std::string& xlabel, std::vector<TextLabel>* out) const;
  /// One row under the title: each future's name in its colour, left to right.
  void Legend(const std::vector<StFuture>& futures, Fonts* fonts,
              std::vector<TextLabel>* out) const;

 private:
  mjrRect viewport_, plot_;
  int frame_height_, px_, line_;
};

}  // namespace ddp::twin::render
