#pragma once

/// @file
/// How a truth (agent → the future it really follows, Scenario::TruthMap and
/// RunMetrics::truth) prints in the summaries, tables, overlays and the report.

#include <map>
#include <string>

namespace ddp::twin {

/// "agent=future,..." in the agents' name order, or "-" for a truth of no agents.
std::string TruthText(const std::map<std::string, std::string>& truth);

}  // namespace ddp::twin
