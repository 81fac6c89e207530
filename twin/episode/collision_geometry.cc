#include "twin/episode/collision_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace ddp::twin {

namespace {

using Eigen::Vector2d;

Vector2d Unit(double heading) { return {std::cos(heading), std::sin(heading)}; }

// [lo, hi] of the box's projection on axis
std::pair<double, double> Projection(const OrientedBox& box, const Vector2d& axis) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vector2d& c : Corners(box)) {
    lo = std::min(lo, c.dot(axis));
    hi = std::max(hi, c.dot(axis));
  }
  return {lo, hi};
}

}  // namespace

Traffic TrafficNow(const World& world, const std::vector<planner::AgentMotion>& truths) {
  Traffic t;
  const EgoTruth ego = world.Ego();
  t.ego = {world.EgoFootprint(), ego.speed * Unit(ego.pose.heading)};
  const double now = world.time();
  for (int i = 0; i < world.agent_count(); ++i) {
    const planner::AgentMotion& m = truths.at(i);
    t.agents.push_back({world.AgentFootprint(i), m.SpeedAt(now) * Unit(m.PoseAt(now).heading)});
  }
  return t;
}

std::optional<double> TimeToCollision(const MovingBox& a, const MovingBox& b, double horizon) {
  // b moves relative to a at w; on each separating axis the projections overlap while
  // a_lo ≤ b_hi + c·t and b_lo + c·t ≤ a_hi (c = w·axis): an interval of t
  const Vector2d w = b.velocity - a.velocity;
  double t_lo = 0.0, t_hi = horizon;
  for (const double heading : {a.box.heading, b.box.heading}) {
    const Vector2d u = Unit(heading);
    for (const Vector2d& axis : {u, Vector2d(-u.y(), u.x())}) {
      const auto [a_lo, a_hi] = Projection(a.box, axis);
      const auto [b_lo, b_hi] = Projection(b.box, axis);
      const double c = w.dot(axis);
      if (c == 0.0) {
        if (a_lo > b_hi || b_lo > a_hi) return std::nullopt;  // separated for ever
        continue;
      }
      const double enter = (a_lo - b_hi) / c, leave = (a_hi - b_lo) / c;
      t_lo = std::max(t_lo, std::min(enter, leave));
      t_hi = std::min(t_hi, std::max(enter, leave));
      if (t_lo > t_hi) return std::nullopt;
    }
  }
  return t_lo;
}

ContactKind ClassifyContact(const MovingBox& ego, const MovingBox& agent) {
  if (ego.velocity.norm() <= kStoppedSpeedMps) return ContactKind::kEgoStopped;
  const Vector2d to_agent = agent.box.centre - ego.box.centre;
  const bool behind = to_agent.dot(Unit(ego.box.heading)) <= -0.5 * ego.box.length;
  const bool closing =
      agent.velocity.norm() > kStoppedSpeedMps && agent.velocity.dot(-to_agent) > 0.0;
  return behind && closing ? ContactKind::kRearEnded : ContactKind::kAtFault;
}

}  // namespace ddp::twin
