#pragma once

/// @file
/// Parsing and validation of the planning problem (FORMATS.md §1) into a PlanningProblem
/// that cannot be invalid. Every error names the offending field by its JSON path.

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

#include "planner/core/planning_problem.h"
#include "planner/core/problem_validation.h"

namespace ddp::planner {

/// A malformed problem: `field()` is the JSON path ("futures[1].obstacles[0].s_lo"). The
/// same type as the library's validation error, so `plan` and MakePlan reject alike.
using ProblemError = ValidationError;

/// Reads the JSON document into a problem (types and the JSON forms: a rectangle or a band),
/// then ValidateProblem (planner/core/problem_validation.h), its field paths mapped back to
/// the document's ("samples[0].t" of a rectangle is "t0"). Throws ProblemError.
PlanningProblem ProblemFromJson(const nlohmann::json& doc);

/// Checks the size limits of planner/core/input_limits.h that hold before parsing: at most
/// kMaxProblemBytes bytes and kMaxJsonDepth levels of nesting (a linear scan, no recursion).
/// Throws ProblemError with field "(document)".
void CheckProblemTextSize(std::string_view text);

/// CheckProblemTextSize, parses (field "(document)" if it is not JSON) and ProblemFromJson.
PlanningProblem ParseProblem(std::string_view text);

/// The weights used when the problem gives none (documented in README.md).
Weights DefaultWeights();

}  // namespace ddp::planner
