#pragma once

/// @file
/// A camera that follows the car: a free MuJoCo camera set from the car's pose each frame.
/// Not mjCAMERA_TRACKING, whose look-at point moves a fraction of the way per
/// mjv_updateScene call (so two renders of one state differ); here the camera depends only on
/// the poses and sim times it was given, and rendering the same state twice gives one image.

#include <mujoco/mujoco.h>

#include <array>
#include <optional>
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
  /// Time constant (s of sim time) of the critically damped filter that moves the chase
  /// camera onto a focus point and back: a new focus swings the view round in about 3 τ,
  /// without overshoot.
  double focus_time_constant_s = 0.25;
  /// The share of the half-frame a framed point may use (the rest is margin).
  double fit = 0.8;
  /// The renderer's vertical field of view (deg) and frame aspect (width / height): what
  /// the framing fits into, and Project's model. SceneRenderer sets them from the model and
  /// the frame size.
  double fovy_deg = 45.0, aspect = 4.0 / 3.0;
  /// The top camera's area of interest {x_min, y_min, x_max, y_max} (m): when set, the top
  /// camera frames it whole from the first frame, image up along the first pose's heading,
  /// and no longer follows the car. Unset: it follows the car at top_distance.
  std::optional<std::array<double, 4>> top_area;
};

/// A free camera's view as MuJoCo builds it from lookat, distance, azimuth and elevation.
struct CameraView {
  std::array<double, 3> lookat{};
  double distance = 1.0, azimuth_deg = 0.0, elevation_deg = 0.0;
};

/// The pixel (x from the left, y from the top) where the world point `p` appears in a
/// width × height frame of `view` with vertical field of view fovy_deg, or nothing when it
/// is behind the camera. Pure arithmetic (no GL): MuJoCo's free-camera pose and a symmetric
/// perspective frustum, as SceneRenderer::Project reads them back after a render.
std::optional<std::array<double, 2>> ProjectPoint(const CameraView& view, double fovy_deg,
                                                  int width, int height,
                                                  const std::array<double, 3>& p);

/// Follows one pose over sim time; the first Update (and any Update back in time) snaps.
class CameraRig final {
 public:
  explicit CameraRig(CameraMode mode, CameraParams params = {});

  /// The followed body is at (x, y, z) with heading yaw (rad) at sim time t (s). `focus`
  /// (world x, y at the body's height): a point the chase camera keeps in the frame with the
  /// body, e.g. the agent that constrains the plan most; the view moves onto it (and back
  /// when it goes) smoothly in sim time. Other cameras ignore it.
  void Update(double x, double y, double z, double yaw, double t,
              std::optional<std::array<double, 2>> focus = std::nullopt);

  /// Writes the current view into a free camera.
  void Apply(mjvCamera* camera) const;
  /// The current view.
  CameraView View() const;

  CameraMode mode() const { return mode_; }

 private:
  CameraMode mode_;
  CameraParams params_;
  bool started_ = false;
  double t_ = 0.0;
  double heading_ = 0.0;  // filtered yaw (rad), unwrapped
  double x_ = 0.0, y_ = 0.0, z_ = 0.0;
  double area_heading_ = 0.0;  // the top area's image-up direction: the first pose's heading
  // the chase framing's lookat offset from its default point (m) and extra distance (m):
  // values and rates of the critically damped filter
  std::array<double, 3> frame_{}, frame_rate_{};
};

}  // namespace ddp::twin::render
