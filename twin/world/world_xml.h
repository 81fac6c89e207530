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

/// MJCF body name of agent i ("agent<i>"; scenario names need not be valid XML names).
std::string AgentBodyName(int i);

/// The composed model: includes car_xml and scene_xml, then adds each agent as a mocap body
/// with one box geom (its footprint × BodyHeight, standing on z = 0), parked far from the scene
/// (x = 1000 + 10 i) until it is posed.
std::string ComposeWorldXml(const std::filesystem::path& car_xml,
                            const std::filesystem::path& scene_xml,
                            const std::vector<AgentBody>& agents);

}  // namespace ddp::twin
