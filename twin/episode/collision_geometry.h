#pragma once

/// @file
/// The geometry behind two safety metrics (FORMATS.md §4), both on the physics' truth:
/// whose fault a contact was (nuPlan's rule: a contact while the ego is stopped, or one where
/// an agent runs into the ego from behind, is not the ego's fault) and the time-to-collision
/// of a constant-velocity extrapolation of the ego and an agent.

#include <Eigen/Dense>
#include <optional>
#include <vector>

#include "planner/geometry/agent_motion.h"
#include "twin/scenario/scenario.h"
#include "twin/world/oriented_box.h"
#include "twin/world/world.h"

namespace ddp::twin {

/// How far ahead (s) time-to-collision extrapolates: a 1/10-scale car at 2.5 m/s covers 7.5 m,
/// several times what it needs to stop (about 1 m at 3 m/s²); further out, holding every
/// velocity says little (agents turn, stop, yield).
inline constexpr double kTimeToCollisionHorizonS = 3.0;

/// A footprint moving at a constant velocity (m/s, world frame).
struct MovingBox {
  OrientedBox box;
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();
};

/// The truth at one instant: the ego's footprint moving along its heading at its speed, and
/// each agent's (scenario order) at its true velocity (its script's speed along its heading).
struct Traffic {
  MovingBox ego;
  std::vector<MovingBox> agents;
};

/// The world's traffic now; `truths` are the agents' true scripts (as the world plays them).
Traffic TrafficNow(const World& world, const std::vector<planner::AgentMotion>& truths);

/// The earliest t in [0, horizon] at which the two boxes, each moving at its velocity with
/// its heading held, overlap (touching counts; 0 when they overlap now); nothing if they do
/// not within the horizon. Exact: the separating-axis test on the four edge normals, each
/// axis's projections moving linearly in t, so the overlap times are one interval.
std::optional<double> TimeToCollision(const MovingBox& a, const MovingBox& b, double horizon);

/// Whose fault a contact is (FORMATS.md §4).
enum class ContactKind {
  kAtFault,     ///< everything else: the ego drove into the agent (front or side, moving)
  kEgoStopped,  ///< the ego's speed ≤ kStoppedSpeedMps (the `stopped` expectation's threshold)
  kRearEnded,   ///< the agent ran into the ego from behind
};

/// Classifies the contact from the state at its first instant. Rear-ended: the agent's centre
/// lies behind the ego's rear face (in the ego footprint's frame, along its heading: x ≤ −L/2)
/// and the agent moves (faster than kStoppedSpeedMps) towards the ego's centre. A side
/// contact while the ego moves is its fault: the twin has no lanes to say whose lane it was.
ContactKind ClassifyContact(const MovingBox& ego, const MovingBox& agent);

}  // namespace ddp::twin
