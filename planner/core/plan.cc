#include "planner/core/plan.h"

namespace ddp::planner {

const char* ToString(Side side) {
  switch (side) {
    case Side::kBefore:
      return "before";
    case Side::kAfter:
      return "after";
    case Side::kNone:
      return "none";
  }
  return "unknown";
}

const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kOk:
      return "ok";
    case PlanStatus::kFallback:
      return "fallback";
    case PlanStatus::kEmergency:
      return "emergency";
  }
  return "unknown";
}

int BranchToFollow(const Plan& plan) {
  int follow = 0;
  for (int i = 1; i < static_cast<int>(plan.branches.size()); ++i) {
    if (plan.branches[i].probability > plan.branches[follow].probability) follow = i;
  }
  return follow;
}

}  // namespace ddp::planner
