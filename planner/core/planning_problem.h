#pragma once

/// @file
/// A validated speed-planning problem (FORMATS.md §1): what `plan PROBLEM.json` reads
/// and what the twin builds every planning cycle from its observations.

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/core/limits.h"
#include "planner/core/st_obstacle.h"

namespace ddp::planner {

/// Which planner answers: the paper's delayed-decision planner or a baseline.
enum class PlannerKind {
  kMulti,         ///< one QP over a shared trunk and a branch per future (the paper)
  kMostLikely,    ///< one trajectory for the most probable future only
  kConservative,  ///< one trajectory that satisfies every future at once
};

/// Every planner, in the order the sweep, the report and their tables list them.
inline constexpr std::array<PlannerKind, 3> kAllPlanners = {
    PlannerKind::kMulti, PlannerKind::kMostLikely, PlannerKind::kConservative};

/// "multi", "most_likely", "conservative".
const char* ToString(PlannerKind kind);

/// The planner of that name (as ToString writes it), or nothing.
std::optional<PlannerKind> PlannerKindFromString(std::string_view name);

/// What an error message lists as the valid planner names.
inline constexpr const char* kPlannerKindChoices = "multi, most_likely or conservative";

/// How the decision step d (end of the shared trunk) is chosen.
struct DecisionConfig {
  enum class Mode {
    kSearch,  ///< the largest feasible d up to the step nearest reveal_time (binary search)
    kFixed,   ///< exactly the step nearest t_d (the paper's tunable look-ahead)
  };
  Mode mode = Mode::kSearch;
  /// Time the true future is revealed (s from now); infinity means "the horizon".
  double reveal_time = std::numeric_limits<double>::infinity();
  /// Look-ahead for kFixed (s from now).
  double t_d = 0.0;
};

struct PlanningProblem {
  Horizon horizon;
  EgoState ego;
  Limits limits;
  Weights weights;
  PlannerKind planner = PlannerKind::kMulti;
  DecisionConfig decision;
  std::vector<Future> futures;  ///< m ≥ 1, probabilities sum to 1
};

}  // namespace ddp::planner
