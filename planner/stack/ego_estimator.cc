#include "planner/stack/ego_estimator.h"

#include <cmath>

namespace ddp::planner {

EgoEstimator::EgoEstimator(const EgoEstimate& start) : estimate_(start), anchor_pose_(start.pose) {}

EgoEstimate EgoEstimator::Update(double now, const std::optional<LocalisationFix>& fix,
                                 const std::optional<bridge::Odometry>& odometry) {
  if (odometry) {
    last_odometry_ = odometry;
    estimate_.speed = odometry->speed;
    recent_.push_back(*odometry);
    // a second of history covers any sane localisation latency
    while (recent_.size() > 2 && recent_[1].stamp < odometry->stamp - 1.0) recent_.pop_front();
  }
  if (fix) {
    estimate_.pose = fix->pose;
    estimate_.localised = true;
    anchor_pose_ = fix->pose;
    anchor_odometry_ = OdometryAt(fix->stamp);
  } else if (last_odometry_ && !anchor_odometry_) {
    // the first odometry sample after the start pose anchors the odometry frame there
    anchor_odometry_ = last_odometry_;
    anchor_pose_ = estimate_.pose;
  }
  if (last_odometry_ && anchor_odometry_) {
    // odometry displacement since the anchor, rotated from the odometry frame into the map
    const double dx = last_odometry_->x - anchor_odometry_->x;
    const double dy = last_odometry_->y - anchor_odometry_->y;
    const double rot = anchor_pose_.heading - anchor_odometry_->yaw;
    const double c = std::cos(rot), s = std::sin(rot);
    estimate_.pose.x = anchor_pose_.x + c * dx - s * dy;
    estimate_.pose.y = anchor_pose_.y + s * dx + c * dy;
    estimate_.pose.heading = anchor_pose_.heading + (last_odometry_->yaw - anchor_odometry_->yaw);
  }
  estimate_.stamp = now;
  return estimate_;
}

std::optional<bridge::Odometry> EgoEstimator::OdometryAt(double t) const {
  if (recent_.empty()) return std::nullopt;
  if (t >= recent_.back().stamp) return recent_.back();
  if (t <= recent_.front().stamp) return recent_.front();
  size_t i = recent_.size() - 1;
  while (recent_[i - 1].stamp > t) --i;
  const bridge::Odometry& a = recent_[i - 1];
  const bridge::Odometry& b = recent_[i];
  const double w = b.stamp > a.stamp ? (t - a.stamp) / (b.stamp - a.stamp) : 1.0;
  bridge::Odometry o = b;
  o.stamp = t;
  o.x = a.x + w * (b.x - a.x);
  o.y = a.y + w * (b.y - a.y);
  o.yaw = a.yaw + w * (b.yaw - a.yaw);
  return o;
}

}  // namespace ddp::planner
