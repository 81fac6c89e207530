#pragma once

/// @file
/// The plan as JSON (FORMATS.md §2): what `plan` prints and the twin logs each cycle.

#include <nlohmann/json.hpp>

#include "planner/core/plan.h"

namespace ddp::planner {

/// Every field of FORMATS.md §2, plus additive ones (stats details, per-branch
/// input_probability and dropped).
nlohmann::json PlanToJson(const Plan& plan);

}  // namespace ddp::planner
