#pragma once

/// @file
/// Contact sheets: key frames of a clip tiled into one image with their times and labels,
/// and comparison sheets (one row per planner, the same times in every column), so a run or
/// a regression is reviewed at a glance. Pure image code: no GL; labels in DejaVu Sans
/// (FreeType, twin/render/text.h), sized as a frame of the tile's height sizes its HUD.

#include <string>
#include <vector>

#include "twin/render/image.h"

namespace ddp::twin::render {

/// One tile: a frame, its sim time and what it is ("reveal", "closest approach", ...).
struct SheetFrame {
  Image image;
  double time_s = 0.0;
  std::string label;  ///< shown after the time; empty: the time only
};

/// Layout of a sheet.
struct SheetOptions {
  int downscale = 2;  ///< tiles are frames shrunk by this integer factor
  int columns = 4;    ///< tiles per row of a contact sheet (comparison sheets: one row each)
  int gap = 6;        ///< pixels between tiles
};

/// The frames in the order given, `columns` per row, each with "t=4.30s label" below it.
/// Throws std::invalid_argument when frames is empty or their sizes differ, FontUnavailable
/// when the font file is missing.
Image ComposeContactSheet(const std::vector<SheetFrame>& frames, const SheetOptions& options = {});

/// One row of a comparison sheet: a title (e.g. the planner) and its frames.
struct SheetRow {
  std::string title;
  std::vector<SheetFrame> frames;
};

/// Rows one above the other, each title in a left column, the frames of a row side by side.
/// Rows may have different numbers of frames; throws std::invalid_argument when there are
/// no frames at all or their sizes differ.
Image ComposeComparisonSheet(const std::vector<SheetRow>& rows, const SheetOptions& options = {});

}  // namespace ddp::twin::render
