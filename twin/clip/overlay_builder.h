#pragma once

/// @file
/// Fills a render::OverlayFrame from the autonomy stack's typed state after a tick: each
/// agent's predicted path per hypothesis in its posterior's shade, the ego's plan mapped to
/// the world through the ego path (trunk, then one branch per future), the HUD fields, the
/// ST inset (every future's obstacles, trunk, branches, t_d and reveal lines) and the speed
/// trace. Only reads the stack, so a run that draws overlays computes what one without does.

#include "planner/stack/autonomy_stack.h"
#include "twin/render/overlay_frame.h"

namespace ddp::twin {

/// What a HUD shows that the stack does not know: the run's identity.
struct OverlayIdentity {
  std::string scenario;
  std::string planner;
  std::string truth;  ///< e.g. "ped=crosses"; empty: not shown
};

/// Keeps one OverlayFrame up to date through a run. Cheap between planning cycles.
class OverlayBuilder final {
 public:
  explicit OverlayBuilder(OverlayIdentity identity);

  /// Before the first tick (the frame at t = 0): the ego's speed as the run starts.
  void OnStart(double speed_mps);

  /// After each tracking tick (EpisodeOptions::on_stack) at run time t: the speed trace
  /// every tick; paths, HUD plan fields and the ST inset when the tick planned (or first).
  void OnStack(const planner::AutonomyStack& stack, double t);

  /// The point the chase camera keeps in view (render::OverlayFrame::camera_focus).
  void SetCameraFocus(std::optional<std::array<double, 2>> xy) { frame_.camera_focus = xy; }

  const render::OverlayFrame& frame() const { return frame_; }

 private:
  void OnPlan(const planner::AutonomyStack& stack);

  render::OverlayFrame frame_;
  bool have_plan_ = false;
};

/// The colour of joint future j (ST bands, ego branches) and of hypothesis j of a
/// one-agent scenario (the same index, so they match there).
render::Rgba FutureColour(int j);

}  // namespace ddp::twin
