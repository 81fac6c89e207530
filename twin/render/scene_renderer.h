#pragma once

/// @file
/// Off-screen frames of a MuJoCo world: its own model copy (off-screen buffer sized to the
/// frame, a sane stat.extent, the quality's settings), scene and GL resources; a free camera
/// following one body; the overlays of an OverlayFrame; read-back flipped to top-down rows.
/// The same state, time and overlays give the same bytes (rendering.md: across processes,
/// threads, and EGL vs OSMesa on Mesa).

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "twin/render/camera_rig.h"
#include "twin/render/gl_context.h"
#include "twin/render/image.h"
#include "twin/render/overlay_frame.h"
#include "twin/render/render_options.h"
#include "twin/render/speed_trace.h"
#include "twin/render/st_inset.h"
#include "twin/render/text.h"
#include "twin/render/text_layer.h"

namespace ddp::twin::render {

/// Renders frames of one model. Not copyable or movable (MuJoCo's GL context refers to it).
class SceneRenderer final {
 public:
  /// Copies `model` and makes the GL resources in `gl`, which must outlive the renderer.
  /// Throws std::invalid_argument when options.follow_body is not a body of the model,
  /// GlUnavailable when the off-screen buffer cannot be made, FontUnavailable when a font
  /// file is missing.
  SceneRenderer(GlContext& gl, const mjModel& model, const RenderOptions& options);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Renders `data` (a state of a model with the same structure as the one given to the
  /// constructor; positions computed, as after mj_step1 or mj_forward) at sim time t, with
  /// the overlays the options enable (none if overlay is null) and the overlay's body tints.
  /// The camera advances to the followed body's pose at t (CameraRig). The image stays valid
  /// until the next Render.
  const Image& Render(const mjData& data, double t, const OverlayFrame* overlay = nullptr);

  /// The pixel (x from the left, y from the top, pixel centres at +0.5) where a world point
  /// appears in the last Render, or nothing when it is behind the camera.
  std::optional<std::array<double, 2>> Project(const std::array<double, 3>& world) const;

  /// Overlay line segments dropped for want of room in the scene, over all renders so far.
  long long dropped_geoms() const { return dropped_geoms_; }
  const RenderOptions& options() const { return options_; }
  const mjModel& model() const { return *model_; }

 private:
  GlContext& gl_;
  RenderOptions options_;
  mjModel* model_ = nullptr;
  mjvScene scene_;
  mjrContext context_;
  mjvOption vis_;
  mjvCamera camera_;
  CameraRig rig_;
  int follow_body_ = -1;
  float width_scale_ = 1.0f;
  std::unique_ptr<StInsetPainter> st_;
  std::unique_ptr<SpeedTracePainter> speed_;
  std::unique_ptr<Fonts> fonts_;
  std::vector<TextLabel> labels_;  // the insets' text, drawn after read-back (reused)
  std::vector<unsigned char> bottom_up_;
  Image image_;
  long long dropped_geoms_ = 0;
};

}  // namespace ddp::twin::render
