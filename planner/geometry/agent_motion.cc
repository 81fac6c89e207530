#include "planner/geometry/agent_motion.h"

#include <algorithm>

namespace ddp::planner {

double AgentMotion::ArcAt(double t) const {
  return std::min(speed_.Distance(0.0, std::max(t, 0.0)), route_.length());
}

Pose2 AgentMotion::PoseAtArc(double s) const {
  const double sc = std::clamp(s, 0.0, route_.length());
  const Point2 p = route_.PointAt(sc);
  return {p.x(), p.y(), route_.HeadingAt(sc)};
}

Pose2 AgentMotion::PoseAt(double t) const { return PoseAtArc(ArcAt(t)); }

double AgentMotion::SpeedAt(double t) const {
  if (speed_.Distance(0.0, std::max(t, 0.0)) >= route_.length()) return 0.0;
  return speed_.SpeedAt(t);
}

}  // namespace ddp::planner
