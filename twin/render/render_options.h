#pragma once

/// @file
/// How a frame is rendered: size, camera, quality and which overlays, plus parsers for the
/// command-line spellings (`--size 640x480`, `--quality fast`, `--overlay hud,st`). Parse
/// errors are std::invalid_argument with one line that names the option.

#include <string>
#include <string_view>

#include "twin/render/camera_rig.h"

namespace ddp::twin::render {

/// fast: no shadows, reflections or multisampling (about 5× faster than the scene's own
/// settings, and no shadow acne on thin road boxes); pretty: the scene's own settings.
enum class Quality { kFast, kPretty };

/// "fast" or "pretty".
const char* ToString(Quality quality);
/// Parses "fast" or "pretty" (errors name --quality).
Quality ParseQuality(std::string_view name);

/// Which overlays a frame draws.
struct OverlaySet {
  bool hud = true;    ///< text fields and the status badge
  bool st = true;     ///< the ST inset
  bool paths = true;  ///< predicted agent paths and the ego plan in the 3D scene
  bool speed = true;  ///< the speed-over-time trace
};

/// Parses "all", "none" or a comma list of hud, st, paths, speed (errors name --overlay).
OverlaySet ParseOverlays(std::string_view spec);
/// The spelling ParseOverlays reads back ("all", "none" or a list).
std::string ToString(const OverlaySet& overlays);

/// Frame size in pixels.
struct FrameSize {
  int width = 640;
  int height = 480;
};

/// Parses "WxH": both even (H.264 4:2:0 needs it) and in [16, 4096] (errors name --size).
FrameSize ParseFrameSize(std::string_view spec);

/// Everything SceneRenderer needs besides the model.
struct RenderOptions {
  FrameSize size;
  CameraMode camera = CameraMode::kChase;
  CameraParams camera_params;
  Quality quality = Quality::kFast;
  OverlaySet overlays;
  /// The camera follows this body (its origin and heading).
  std::string follow_body = "car";
  /// stat.extent of the renderer's model copy (m). It sets the near clip plane (0.01 ·
  /// extent); bodies parked far away (agents at x ≈ 1000) inflate the model's own value until
  /// the near plane swallows the scene and frames come out blank.
  double extent_m = 20.0;
  /// Room in the scene for overlay geoms (one per polyline segment); the rest are dropped.
  int max_overlay_geoms = 4000;
};

}  // namespace ddp::twin::render
