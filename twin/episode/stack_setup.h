#pragma once

/// @file
/// The autonomy stack's configuration for a scenario and a car: what the car knows before a
/// run. One definition for the episode that drives the car and the replay of its record
/// (`twin replay`), so that a replay rebuilds exactly the stack the run had.

#include "planner/stack/autonomy_stack.h"
#include "twin/car/car_config.h"
#include "twin/episode/episode.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {

/// The path, footprints, agents with their hypotheses and margins, limits, weights and
/// prediction of `scenario`; the car's tracking geometry and calibrated latency; the planner,
/// its QP backend and the loop's rates from `options`; the start on the path's first point.
planner::StackConfig MakeStackConfig(const Scenario& scenario, const CarConfig& car,
                                     const EpisodeOptions& options);

}  // namespace ddp::twin
