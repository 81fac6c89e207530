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

}  // namespace ddp::planner
