#include "planner/control/tracking_controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>

#include "planner/core/finite.h"

namespace ddp::planner {
namespace {}  // namespace

void Validate(const TrackingParams& p) {
  RequireFinite(p.wheelbase, "tracking wheelbase");
  RequireFinite(p.max_steering, "tracking max_steering");
  RequireFinite(p.lookahead_min, "tracking lookahead_min");
  RequireFinite(p.lookahead_gain, "tracking lookahead_gain");
  RequireFinite(p.actuator_lead, "tracking actuator_lead");
  if (p.wheelbase <= 0.0) throw std::invalid_argument("tracking wheelbase must be positive");
  if (p.max_steering <= 0.0 || p.max_steering >= std::numbers::pi / 2) {
    throw std::invalid_argument("tracking max_steering must lie in (0, pi/2)");
  }
  if (p.lookahead_min <= 0.0) {
    throw std::invalid_argument("tracking lookahead_min must be positive");
  }
  if (p.lookahead_gain < 0.0) throw std::invalid_argument("tracking lookahead_gain must be >= 0");
  if (p.actuator_lead < 0.0) throw std::invalid_argument("tracking actuator_lead must be >= 0");
}

double PlannedSpeedAt(const SpeedPlan& plan, double t) {
  if (plan.v.size() == 0) throw std::invalid_argument("speed plan v has no steps");
  if (!std::isfinite(plan.dt) || plan.dt <= 0.0) {
    throw std::invalid_argument("speed plan dt must be positive");
  }
  const double x = (t - plan.stamp) / plan.dt;  // fractional step index
  const Eigen::Index last = plan.v.size() - 1;
  if (!(x > 0.0)) return plan.v[0];
  if (x >= static_cast<double>(last)) return plan.v[last];
  const Eigen::Index k = static_cast<Eigen::Index>(x);
  const double f = x - static_cast<double>(k);
  return plan.v[k] + f * (plan.v[k + 1] - plan.v[k]);
}

TrackingController::TrackingController(Path reference, TrackingParams params)
    : reference_(std::move(reference)), params_(params) {
  Validate(params_);
}

double TrackingController::Lookahead(double speed) const {
  return std::max(params_.lookahead_min, params_.lookahead_gain * std::max(speed, 0.0));
}

double TrackingController::Steering(const Pose2& rear_axle, double speed) const {
  RequireFinite(rear_axle.x, "tracking pose x");
  RequireFinite(rear_axle.y, "tracking pose y");
  RequireFinite(rear_axle.heading, "tracking pose heading");
  RequireFinite(speed, "tracking speed");
  const Point2 axle(rear_axle.x, rear_axle.y);
  const double s = reference_.Project(axle).s;
  // beyond the end the path continues straight, so the goal point always exists
  const Eigen::Vector2d to_goal = reference_.PointAt(s + Lookahead(speed)) - axle;
  const double d2 = to_goal.squaredNorm();
  if (d2 < 1e-12) return 0.0;
  // goal's lateral coordinate in the car frame: d·sin α
  const double lateral =
      -std::sin(rear_axle.heading) * to_goal.x() + std::cos(rear_axle.heading) * to_goal.y();
  const double curvature = 2.0 * lateral / d2;
  const double steering = std::atan(params_.wheelbase * curvature);
  return std::clamp(steering, -params_.max_steering, params_.max_steering);
}

TrackingCommand TrackingController::Command(const Pose2& rear_axle, double speed,
                                            const SpeedPlan& plan, double now) const {
  RequireFinite(now, "tracking now");
  TrackingCommand command;
  command.steering = Steering(rear_axle, speed);
  command.speed = std::max(0.0, PlannedSpeedAt(plan, now + params_.actuator_lead));
  return command;
}

}  // namespace ddp::planner
