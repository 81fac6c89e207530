#pragma once

/// @file
/// A camera that follows the car: a free MuJoCo camera set from the car's pose each frame.
/// Not mjCAMERA_TRACKING, whose look-at point moves a fraction of the way per
/// mjv_updateScene call (so two renders of one state differ); here the camera depends only on
/// the poses and sim times it was given, and rendering the same state twice gives one image.

#include <mujoco/mujoco.h>

#include <string_view>

namespace ddp::twin::render {

/// chase: behind and above; top: straight down, heading up; side: from the car's right.
enum class CameraMode { kChase, kTop, kSide };

/// "chase", "top" or "side".
const char* ToString(CameraMode mode);
/// Parses a CameraMode name; throws std::invalid_argument naming the value otherwise.
CameraMode ParseCameraMode(std::string_view name);

/// Distances for a 1/10-scale car (m, degrees, s).
struct CameraParams {
  double chase_distance = 2.4, chase_elevation_deg = -22.0, chase_lead = 0.9;
  double top_distance = 7.0, top_lead = 1.5;
  double side_distance = 3.6, side_elevation_deg = -14.0, side_lead = 0.4;
  /// Time constant of the heading filter (s of sim time): steering wobble does not shake
  /// the picture, a turn still brings the camera round.
  double heading_time_constant_s = 0.5;
};

/// Follows one pose over sim time; the first Update (and any Update back in time) snaps.
class CameraRig final {
 public:
  explicit CameraRig(CameraMode mode, CameraParams params = {});

  /// The followed body is at (x, y, z) with heading yaw (rad) at sim time t (s).
  void Update(double x, double y, double z, double yaw, double t);

  /// Writes the current view into a free camera.
  void Apply(mjvCamera* camera) const;

  CameraMode mode() const { return mode_; }

 private:
  CameraMode mode_;
  CameraParams params_;
  bool started_ = false;
  double t_ = 0.0;
  double heading_ = 0.0;  // filtered yaw (rad), unwrapped
  double x_ = 0.0, y_ = 0.0, z_ = 0.0;
};

}  // namespace ddp::twin::render
