#pragma once

/// @file
/// What a frame shows beyond the physics: plain data, filled by whoever owns the plan (the
/// episode loop), drawn by SceneRenderer. No planner types on purpose: the renderer must not
/// change when the planner's headers do.

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ddp::twin::render {

/// A colour, components in [0, 1].
struct Rgba {
  float r = 1.0f, g = 1.0f, b = 1.0f, a = 1.0f;
};

/// How alarming the plan's status is; kFallback and kEmergency get a coloured badge.
enum class StatusLevel { kOk, kFallback, kEmergency };

/// The head-up display: one labelled line per field, the status as a badge. The time shown is
/// the frame's own (SceneRenderer::Render's t), so it is exact between planning ticks.
struct HudFields {
  std::string scenario;                   ///< scenario name
  std::string planner;                    ///< multi | most_likely | conservative | ...
  std::string truth;                      ///< e.g. "ped=crosses"; empty: not shown
  double speed_mps = 0.0;                 ///< ego speed (m/s)
  std::optional<double> decision_time_s;  ///< t_d of the current plan, relative to its start
  std::optional<double> reveal_time_s;    ///< reveal time of the current problem, relative
  std::string status = "ok";              ///< the plan status as a word (ok, fallback, ...)
  StatusLevel status_level = StatusLevel::kOk;
  std::vector<std::string> notes;  ///< extra "label: value" lines, shown as given
  /// The future the ego follows (an index of StInset::futures), marked in the HUD's legend.
  std::optional<int> followed_future;
};

/// A body drawn in a colour: its geoms of `group` take `colour` (an agent in the colour of
/// its most likely hypothesis, as its predicted paths).
struct BodyTint {
  std::string body;  ///< MJCF body name
  int group = 2;     ///< geom group painted (twin/world/world_xml.h kAgentPaintGroup)
  Rgba colour;
};

/// A line strip in the world plane, drawn as screen-space lines a little above the ground.
struct Polyline {
  std::vector<std::array<double, 2>> xy;  ///< world x, y (m); fewer than 2 points: not drawn
  Rgba colour;
  float width_px = 3.0f;  ///< line width in pixels (at 640×480; scaled with frame height)
  double z = 0.03;        ///< height above z = 0 (m), clear of road markings
};

/// One obstacle of one future in the ST plane: the occupied arc lengths per time sample,
/// held constant until the next sample (a rectangle is a band of two samples).
struct StBand {
  std::vector<double> t;     ///< s, relative to the plan's start, increasing
  std::vector<double> s_lo;  ///< m along the ego path
  std::vector<double> s_hi;  ///< m, >= s_lo
};

/// One future's obstacles, in that future's colour.
struct StFuture {
  std::string name;
  double probability = 0.0;
  Rgba colour;
  std::vector<StBand> obstacles;
};

/// A trajectory s(t) in the ST plane.
struct StCurve {
  std::vector<double> t;  ///< s, relative to the plan's start
  std::vector<double> s;  ///< m along the ego path
  Rgba colour;
};

/// The ST inset: every future's obstacles, the shared trunk, every branch, and the decision
/// and reveal times as vertical lines. Empty (no futures, no curves): not drawn.
struct StInset {
  std::vector<StFuture> futures;
  StCurve trunk;                          ///< t in [0, t_d]
  std::vector<StCurve> branches;          ///< one per future, in its colour, from t_d on
  std::optional<double> decision_time_s;  ///< relative
  std::optional<double> reveal_time_s;    ///< relative
  double horizon_s = 5.0;                 ///< t axis range [0, horizon_s]
  /// s axis range; unset: from the data (curves and obstacles), padded.
  std::optional<std::array<double, 2>> s_range;
};

/// Ego speed over time: drawn over the last window_s seconds up to the frame time.
struct SpeedTrace {
  std::vector<double> t;  ///< s, absolute sim time, increasing
  std::vector<double> v;  ///< m/s
  double window_s = 10.0;
  double v_max = 3.0;  ///< top of the v axis (m/s)
};

/// Everything a frame draws on top of the physics. Cheap to keep one and update it in place.
struct OverlayFrame {
  HudFields hud;
  std::vector<Polyline> paths;  ///< agents' predictions, the ego plan (trunk, branches)
  StInset st;
  SpeedTrace speed;
  std::vector<BodyTint> tints;  ///< drawn whenever the overlay is given, whatever --overlay says
  /// A world point (x, y) the chase camera keeps in the frame with the car: the agent that
  /// constrains the plan most (twin/clip/conflict_focus.h); unset: the camera follows the car.
  std::optional<std::array<double, 2>> camera_focus;
};

/// The i-th colour of a fixed palette for futures and hypotheses (cycles after 8).
Rgba PaletteColour(int i);

/// `base` faded toward grey as probability p in [0, 1] falls, so likely futures stand out
/// while unlikely ones stay visible.
Rgba WithProbability(const Rgba& base, double p);

}  // namespace ddp::twin::render
