#pragma once

/// @file
/// Parsing and validation of the planning problem (interfaces.md §1) into a PlanningProblem
/// that cannot be invalid. Every error names the offending field by its JSON path.

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "planner/core/planning_problem.h"

namespace ddp::planner {

/// A malformed problem: `field()` is the JSON path ("futures[1].obstacles[0].s_lo").
class ProblemError : public std::invalid_argument {
 public:
  ProblemError(std::string field, const std::string& reason)
      : std::invalid_argument(field + ": " + reason), field_(std::move(field)) {}
  const std::string& field() const { return field_; }

 private:
  std::string field_;
};

/// Validates a parsed JSON document. Throws ProblemError.
PlanningProblem ProblemFromJson(const nlohmann::json& doc);

/// Parses text (throws ProblemError with field "(document)" if it is not JSON) and validates.
PlanningProblem ParseProblem(const std::string& text);

/// The weights used when the problem gives none (documented in README.md).
Weights DefaultWeights();

}  // namespace ddp::planner
