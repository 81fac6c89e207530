#pragma once

/// @file
/// Composes the MJCF of one run at load time: the car, a scene and one mocap body per agent.
/// The car and scene files are pulled in by <include> (absolute paths); agents are generated.

#include <filesystem>
#include <string>
#include <vector>

#include "twin/world/agent_body.h"

namespace ddp::twin {

/// Contact bits of models/car.xml: 1 ground, 2 ego wheel, 4 ego chassis, 8 agent.
inline constexpr int kAgentContype = 8;
/// Agents are hit by the ego's wheels (2) and chassis (4), nothing else.
inline constexpr int kAgentConaffinity = 2 | 4;

/// Geom group of an agent's painted parts (a pedestrian's body, a car's body and cabin):
/// a renderer may paint them in the colour of the agent's futures. Detail parts (head,
/// wheels, windscreen) are group 1; the collision box is group 3, hidden by default.
inline constexpr int kAgentPaintGroup = 2;
/// Geom group of an agent's unpainted visual parts.
inline constexpr int kAgentDetailGroup = 1;

/// MJCF body name of agent i ("agent<i>"; scenario names need not be valid XML names).
std::string AgentBodyName(int i);

/// The composed model: includes car_xml and scene_xml, then adds each agent as a mocap body
/// parked far from the scene (x = 1000 + 10 i) until it is posed, with one collision box
/// named agent<i> (its footprint × BodyHeight, standing on z = 0, hidden in group 3) and
/// visual geoms agent<i>_* drawn VisualHeight(kind, scale) tall: a pedestrian's capsule body
/// and sphere head, a car's body, cabin, windscreen and four wheels. The visual geoms never
/// collide and weigh nothing, so the physics is that of the boxes alone; without
/// visual_bodies (a world nobody draws) they are left out.
std::string ComposeWorldXml(const std::filesystem::path& car_xml,
                            const std::filesystem::path& scene_xml,
                            const std::vector<AgentBody>& agents, double scale,
                            bool visual_bodies = true);

}  // namespace ddp::twin
