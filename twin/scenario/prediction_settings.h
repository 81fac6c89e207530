#pragma once

/// @file
/// A scenario's optional `prediction` block (models/scenarios/README.md "Prediction"): the
/// tracker, rate, band and gate parameters of the stack's prediction (README "Prediction that
/// follows the observation") for a study that tunes them. Every key is optional; what is given
/// replaces planner::PredictionParams' default and is checked by planner::Validate, whose
/// message names the field (`prediction: gate.enter must be > 0` → exit 2).

#include <optional>

#include "planner/predict/prediction.h"
#include "twin/io/yaml_fields.h"

namespace ddp::twin {

/// The defaults with the block's values; nothing given: the defaults. Throws InputError naming
/// the file and field for an unknown key, a value that is not a finite number (a whole number
/// for gate.cycles) or one the planner refuses. observation_noise is not set here (the
/// scenario's observation_noise states it).
planner::PredictionParams ParsePrediction(const std::optional<Field>& block);

}  // namespace ddp::twin
