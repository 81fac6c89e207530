#pragma once

/// @file
/// The twin's bad input (scenario and car YAML, options, output paths, --bridge): the
/// planner's InputError, so `twin` exits 2 for it and for a planner ValidationError alike.

#include "planner/core/input_error.h"

namespace ddp::twin {

/// Invalid input: the message starts with the file and the field path, or with the option.
class InputError : public planner::InputError {
 public:
  using planner::InputError::InputError;
};

}  // namespace ddp::twin
