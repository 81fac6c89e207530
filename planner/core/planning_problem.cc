#include "planner/core/planning_problem.h"

namespace ddp::planner {

const char* ToString(PlannerKind kind) {
  switch (kind) {
    case PlannerKind::kMulti:
      return "multi";
    case PlannerKind::kMostLikely:
      return "most_likely";
    case PlannerKind::kConservative:
      return "conservative";
  }
  return "unknown";
}

std::optional<PlannerKind> PlannerKindFromString(std::string_view name) {
  for (PlannerKind kind : kAllPlanners) {
    if (name == ToString(kind)) return kind;
  }
  return std::nullopt;
}

}  // namespace ddp::planner
