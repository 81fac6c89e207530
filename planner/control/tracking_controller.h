#pragma once

/// @file
/// Tracking at the control rate (~50 Hz): pure-pursuit steering on the ego's reference path
/// and a speed command read from the current plan a little ahead of time (actuator lag).
/// The output is in planner terms; the twin or the car converts it to a bridge DriveCommand.

#include <Eigen/Dense>

#include "planner/geometry/path.h"
#include "planner/geometry/pose2.h"

namespace ddp::planner {

/// Gains and car geometry of the tracker (defaults: the F1TENTH car of vesc-protocol.md).
struct TrackingParams {
  double wheelbase = 0.3302;     ///< m, rear to front axle
  double max_steering = 0.4189;  ///< rad, |δ| is clamped to it
  /// Lookahead distance ld = max(lookahead_min, lookahead_gain · v): a floor keeps low-speed
  /// steering calm, the speed term keeps the closed loop's damping independent of v.
  double lookahead_min = 0.6;   ///< m
  double lookahead_gain = 0.5;  ///< s
  /// The speed command is the plan's speed this long after now, to make up for the lag of
  /// the motor's speed loop.
  double actuator_lead = 0.05;  ///< s
};

/// Throws std::invalid_argument naming the field: non-finite values, wheelbase ≤ 0,
/// max_steering outside (0, π/2), lookahead_min ≤ 0, lookahead_gain < 0, actuator_lead < 0.
void Validate(const TrackingParams& params);

/// What the tracker asks of the car: speed (m/s, ≥ 0) and front-wheel angle (rad, left +).
struct TrackingCommand {
  double speed = 0.0;
  double steering = 0.0;
};

/// The speed profile to track: one branch of a plan. Within the trunk every branch is the
/// same; after the decision step the caller passes the branch of the currently most
/// probable future.
struct SpeedPlan {
  double stamp = 0.0;  ///< run time (s) of the plan's step 0
  double dt = 0.1;     ///< s between steps
  Eigen::VectorXd v;   ///< planned speed at stamp + k·dt, k = 0..N
};

/// Planned speed at run time t: linear between steps, v_0 before the plan, v_N after it.
/// Throws std::invalid_argument if the plan has no steps or dt ≤ 0.
double PlannedSpeedAt(const SpeedPlan& plan, double t);

/// Pure-pursuit path tracker with a speed feed-through from the plan.
class TrackingController final {
 public:
  /// Throws std::invalid_argument if the params are invalid.
  explicit TrackingController(Path reference, TrackingParams params = {});

  /// Lookahead distance at speed v (m): max(lookahead_min, lookahead_gain · max(v, 0)).
  double Lookahead(double speed) const;

  /// Pure pursuit from the rear axle: aim at the path point one lookahead beyond the
  /// projection of the axle, drive the circle through it tangent to the heading
  /// (κ = 2·sin α / d, d the distance to that point), δ = atan(wheelbase·κ), clamped.
  /// Throws std::invalid_argument if the pose or speed is not finite.
  double Steering(const Pose2& rear_axle, double speed) const;

  /// Steering as above and the plan's speed at now + actuator_lead (never negative: the
  /// solver's tolerance may leave −1e-5 where the plan means a stop).
  TrackingCommand Command(const Pose2& rear_axle, double speed, const SpeedPlan& plan,
                          double now) const;

  const Path& reference() const { return reference_; }
  const TrackingParams& params() const { return params_; }

 private:
  Path reference_;
  TrackingParams params_;
};

}  // namespace ddp::planner
