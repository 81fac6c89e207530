#pragma once

/// @file
/// The one check every layer of the planner makes at its edge: a value that must be finite.

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace ddp::planner {

/// Throws std::invalid_argument("<what> must be finite") when `value` is NaN or infinite.
inline void RequireFinite(double value, std::string_view what) {
  if (!std::isfinite(value)) throw std::invalid_argument(std::string(what) + " must be finite");
}

}  // namespace ddp::planner
