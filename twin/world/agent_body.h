#pragma once

/// @file
/// The physical body of a traffic agent in the twin: a box of the scenario's footprint and a
/// height set by its kind, on a mocap body (moved by script, never by physics).

#include <optional>
#include <string>

namespace ddp::twin {

/// What an agent is (FORMATS.md §3 `type`).
enum class AgentKind { kPedestrian, kCar };

/// The scenario spelling of a kind: "pedestrian" or "car".
std::string KindName(AgentKind kind);

/// The kind for a scenario spelling, or nullopt if it names none.
std::optional<AgentKind> ParseKind(const std::string& name);

/// Height (m) of an agent's box: a standing adult (1.7) or a 1/10-scale car (0.2).
double BodyHeight(AgentKind kind);

/// An agent's body: its footprint (the box's plan) and kind.
struct AgentBody {
  std::string name;  ///< the scenario's agent name (messages, reports)
  AgentKind kind = AgentKind::kPedestrian;
  double length = 0.3;  ///< along its heading (m)
  double width = 0.3;   ///< across it (m)
};

}  // namespace ddp::twin
