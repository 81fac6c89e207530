#include "planner/stack/ego_estimator.h"

#include <cmath>

namespace ddp::planner {

EgoEstimator::EgoEstimator(const EgoEstimate& start) : estimate_(start), anchor_pose_(start.pose) {}

EgoEstimate EgoEstimator::Update(double now, const std::optional<LocalisationFix>& fix,
                                 const std::optional<bridge::Odometry>& odometry) {
  if (odometry) {
    last_odometry_ = odometry;
    estimate_.speed = odometry->speed;
  }
  if (fix) {
    estimate_.pose = fix->pose;
    estimate_.localised = true;
    anchor_pose_ = fix->pose;
    anchor_odometry_ = last_odometry_;
  } else if (last_odometry_) {
    if (!anchor_odometry_) {
      // the first odometry sample after the start pose anchors the odometry frame there
      anchor_odometry_ = last_odometry_;
      anchor_pose_ = estimate_.pose;
    }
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

}  // namespace ddp::planner
