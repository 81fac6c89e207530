#pragma once

/// @file
/// The physical body of a traffic agent in the twin: a box of the scenario's footprint and a
/// height set by its kind, on a mocap body (moved by script, never by physics), and what it
/// looks like: a figure or a car drawn to the world's scale (visual geoms only).

#include <optional>
#include <string>

namespace ddp::twin {

/// What an agent is (FORMATS.md §3 `type`).
enum class AgentKind { kPedestrian, kCar };

/// The scenario spelling of a kind: "pedestrian" or "car".
std::string KindName(AgentKind kind);

/// The kind for a scenario spelling, or nullopt if it names none.
std::optional<AgentKind> ParseKind(const std::string& name);

/// Height (m) of an agent's collision box: 1.7 for a pedestrian, 0.2 for a car. It only has
/// to clear the ego's chassis (0.15 m); it stays as it is so the physics keeps its bits.
double BodyHeight(AgentKind kind);

/// Height (m) of a full-size agent: a standing adult (1.7) or a passenger car (1.5).
double FullSizeHeight(AgentKind kind);

/// Height (m) an agent is drawn at in a world of `scale` (car.yaml `geometry.world_scale`):
/// FullSizeHeight × scale, so a pedestrian is 0.17 m tall next to a 1/10-scale car.
double VisualHeight(AgentKind kind, double scale);

/// An agent's body: its footprint (the box's plan) and kind.
struct AgentBody {
  std::string name;  ///< the scenario's agent name (messages, reports)
  AgentKind kind = AgentKind::kPedestrian;
  double length = 0.3;  ///< along its heading (m)
  double width = 0.3;   ///< across it (m)
};

}  // namespace ddp::twin
