#pragma once

/// @file
/// The ego estimate the stack plans and tracks from: where the car is and how fast it goes,
/// from what the car can measure — a localisation fix (pose in the map frame) when one
/// arrives, and the bridge's wheel odometry (vesc_to_odom). Between fixes the pose is carried
/// forward by odometry: the last fix anchors the odometry frame in the map frame. A fix that
/// arrives late (stamped before now: localisation latency) is anchored to the odometry pose at
/// its stamp, interpolated from the recent samples, so the latency does not turn into lag.

#include <deque>
#include <optional>

#include "bridge/core/drive_command.h"
#include "planner/geometry/pose2.h"

namespace ddp::planner {

/// A localisation fix: the rear axle's pose in the map (world) frame at `stamp`.
struct LocalisationFix {
  double stamp = 0.0;
  Pose2 pose;
};

/// The stack's belief about the ego, in the map frame.
struct EgoEstimate {
  double stamp = 0.0;      ///< s, run time
  Pose2 pose;              ///< rear-axle centre and heading
  double speed = 0.0;      ///< m/s along the heading, ≥ 0 in normal driving
  bool localised = false;  ///< false until a first fix (or a known start pose) anchors the pose
};

/// Fuses localisation and odometry into an EgoEstimate. One instance per run.
class EgoEstimator final {
 public:
  /// `start` is the known starting pose and speed (a fix at t = 0 for the twin; the car's
  /// surveyed start pose on the real car); speed holds until the first odometry sample.
  explicit EgoEstimator(const EgoEstimate& start);

  /// Takes this tick's inputs (either may be absent) and returns the estimate at `now`:
  /// the last fix moved by the odometry since its stamp. The speed is the latest odometry
  /// speed.
  EgoEstimate Update(double now, const std::optional<LocalisationFix>& fix,
                     const std::optional<bridge::Odometry>& odometry);

  const EgoEstimate& estimate() const { return estimate_; }

 private:
  EgoEstimate estimate_;
  // odometry pose at the last anchor, and the map pose it corresponds to
  std::optional<bridge::Odometry> anchor_odometry_;
  Pose2 anchor_pose_;
  std::optional<bridge::Odometry> last_odometry_;
  std::deque<bridge::Odometry> recent_;  // odometry samples of the last second, oldest first

  // the odometry pose at time t (linear between samples; the oldest one before them)
  std::optional<bridge::Odometry> OdometryAt(double t) const;
};

}  // namespace ddp::planner
