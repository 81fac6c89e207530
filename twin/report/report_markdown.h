#pragma once

/// @file
/// report.md of `twin report`: how it was made, the claims table with a verdict per claim,
/// the time-to-goal and reveal-speed tables behind them, the robustness table and the
/// plots. Formatting only: every number comes from ComputeClaims / ComputeRobustness. The
/// text holds no wall-clock figure, so the same runs give the same bytes.

#include <string>
#include <vector>

#include "twin/report/claims.h"
#include "twin/report/report_plots.h"
#include "twin/report/report_case.h"
#include "twin/report/robustness.h"

namespace ddp::twin {

/// How the report was made.
struct ReportMethod {
  std::string command;  ///< the command line as given
  std::vector<std::string> scenarios;
  int seeds = 0;
  std::string shard;  ///< "I/N" or empty
  size_t runs = 0;
  /// A partial merge (`twin report merge --allow-missing`): the manifest's runs no shard had.
  size_t missing = 0;
  std::vector<Perturbation> perturbations;
  ClaimOptions claim_options;
};

std::string ReportMarkdown(const ReportMethod& method, const ClaimsReport& claims,
                           const std::vector<RobustnessRow>& robustness,
                           const std::vector<PlotFiles>& plots);

}  // namespace ddp::twin
