#pragma once

/// @file
/// The verdicts of `twin sweep` (and of `twin sweep merge`, which judges the merged runs the
/// same way): every run checked against its scenario's expectations — a relative one against
/// the runs made under the same perturbation among those given, so after a merge every
/// relative expectation has its other run —, the table and the summary line printed, and the
/// --json array built (models/FORMATS.md §4 per run, plus its id, perturbation and verdicts).

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "twin/episode/run_metrics.h"
#include "twin/sweep/sweep.h"

namespace ddp::twin {

/// What JudgeSweep found.
struct SweepVerdicts {
  nlohmann::json runs = nlohmann::json::array();  ///< the --json array
  int failed = 0;                                 ///< runs with an expectation that does not hold
  int unchecked = 0;  ///< runs with a relative expectation whose other run is absent
};

/// Judges runs[i], made by cases[i] and named ids[i] (the three of one length), printing the
/// table on `out`.
SweepVerdicts JudgeSweep(const std::vector<SweepCase>& cases, const std::vector<RunMetrics>& runs,
                         const std::vector<std::string>& ids, std::ostream& out);

}  // namespace ddp::twin
