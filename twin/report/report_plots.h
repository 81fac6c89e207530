#pragma once

/// @file
/// The report's plots, drawn by gnuplot (Debian gnuplot-nox; no rasteriser of our own):
/// per scenario and truth, the ego's true speed over time under the three planners (seed 0,
/// the reveal marked), and the ST graph of multi's last plan before the reveal — every
/// future's obstacles as bands, the shared trunk and one branch per future. Each plot keeps
/// its data (.dat) and script (.gp) beside the PNG, so it can be redrawn or checked.

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "twin/report/report_case.h"

namespace ddp::twin {

/// gnuplot is missing or cannot draw PNGs.
struct GnuplotUnavailable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The PNG terminal gnuplot on PATH offers: "pngcairo", else "png" (libgd). Throws
/// GnuplotUnavailable when there is no gnuplot or it has neither.
std::string FindGnuplotTerminal();

struct PlotFiles {
  std::string scenario;
  std::string truth;
  std::string speed_png;              ///< relative to the report directory
  std::optional<std::string> st_png;  ///< when multi's run had a reveal
};

/// Draws the plots of the traced runs into dir/plots/ with gnuplot's `terminal`; returns
/// them in the runs' order of (scenario, truth). Throws std::runtime_error when gnuplot fails.
std::vector<PlotFiles> WritePlots(const std::filesystem::path& dir,
                                  const std::vector<CaseResult>& results,
                                  const std::string& terminal);

/// `text` as a single-quoted gnuplot string: a quote doubled, nothing else special (gnuplot
/// expands `command` and @macro inside double quotes, never inside single ones). Throws
/// std::invalid_argument for a control character (a line break would end the command).
std::string GnuplotString(std::string_view text);

/// "ped=crosses,car=turns" → "ped-crosses_car-turns" (a file name part).
std::string TruthSlug(const std::string& truth_text);

}  // namespace ddp::twin
