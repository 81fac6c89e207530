#pragma once

/// @file
/// The twin's bad input (scenario and car YAML, options, output paths, --bridge) is the
/// planner's InputError, one type, so `twin` exits 2 for it and for a planner ValidationError
/// alike, and for nothing else.

#include "planner/core/input_error.h"

namespace ddp::twin {

/// Invalid input: the message starts with the file and the field path, or with the option.
using InputError = planner::InputError;

}  // namespace ddp::twin
