#include "twin/world/agent_body.h"

namespace ddp::twin {

std::string KindName(AgentKind kind) {
  return kind == AgentKind::kPedestrian ? "pedestrian" : "car";
}

std::optional<AgentKind> ParseKind(const std::string& name) {
  if (name == "pedestrian") return AgentKind::kPedestrian;
  if (name == "car") return AgentKind::kCar;
  return std::nullopt;
}

double BodyHeight(AgentKind kind) { return kind == AgentKind::kPedestrian ? 1.7 : 0.2; }

double FullSizeHeight(AgentKind kind) { return kind == AgentKind::kPedestrian ? 1.7 : 1.5; }

double VisualHeight(AgentKind kind, double scale) { return FullSizeHeight(kind) * scale; }

}  // namespace ddp::twin
