#pragma once

/// @file
/// What `twin calibrate` writes: car.yaml's `calibration:` block, the car's mapping keys as
/// its file has them and the stand's measurements in place of the latency (models/FORMATS.md,
/// "twin calibrate"; models/README.md lists the keys), so the block pastes over the file's.

#include <string>

#include "bridge/core/step_response.h"
#include "twin/car/car_config.h"

namespace ddp::twin {

/// The block as YAML text, first line "calibration:", `note` as a comment line above it (how
/// and when it was measured). The mapping keys are `car`'s; actuation_latency_s and the
/// speed loop's keys are the summary's means, the *_spread keys their standard deviations.
/// std::invalid_argument when a measurement lies outside the range car.yaml allows for it
/// (car_limits): the file written must load.
std::string CalibrationBlock(const CarConfig& car, const bridge::StepResponseSummary& summary,
                             const std::string& note);

}  // namespace ddp::twin
