#pragma once

/// @file
/// Records a run while it simulates: frames at their exact times (FrameClock), rendered by a
/// SceneRenderer with the caller's overlays, into an MP4 and/or a PNG directory, and key
/// frames kept for a contact sheet. The recorder only reads the physics state: a run with a
/// clip computes exactly what a run without one does.
///
/// Per physics step, the loop calls OnPhysicsStep (once at t = 0 after the reset, then after
/// every step); most calls only compare a step index. At planning and tracking ticks the
/// loop updates its one OverlayFrame in place; KeepFrame marks moments for the sheet.
///
/// ```cpp
/// render::ClipRecorder rec(world.model(), world.timestep(), clip_options);  // before the run
/// render::OverlayFrame overlay;
/// rec.OnPhysicsStep(world.data(), world.time(), overlay);                   // t = 0
/// for (each physics step) {
///   world.Step(1);
///   if (planning tick) { /* overlay.paths, overlay.st, overlay.hud from the typed plan */ }
///   if (tracking tick) { overlay.hud.speed_mps = v; overlay.speed.t/v.push_back(...); }
///   rec.OnPhysicsStep(world.data(), world.time(), overlay);
///   if (new minimum clearance) rec.KeepFrame("closest approach");
///   if (reveal just passed) rec.KeepFrame("reveal");
/// }
/// const render::ClipSummary summary = rec.Finish(world.time());
/// ```

#include <mujoco/mujoco.h>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "twin/render/contact_sheet.h"
#include "twin/render/frame_clock.h"
#include "twin/render/frame_sink.h"
#include "twin/render/gl_context.h"
#include "twin/render/overlay_frame.h"
#include "twin/render/render_options.h"
#include "twin/render/scene_renderer.h"

namespace ddp::twin::render {

/// What to record and how.
struct ClipOptions {
  std::filesystem::path mp4;         ///< H.264 MP4 to write; empty: none
  std::filesystem::path frames_dir;  ///< directory of numbered PNGs; empty: none
  std::filesystem::path sheet;       ///< contact-sheet PNG of the kept frames; empty: none
  double fps = 30.0;                 ///< frames per simulated second, [kMinClipFps, kMaxClipFps]
  int crf = 23;                      ///< x264 quality (lower: larger, better)
  GlBackend gl = GlBackend::kEgl;
  RenderOptions render;
  /// Sim times whose frames are kept for sheets (nearest frame), e.g. the same times for
  /// every planner of a comparison sheet; the first and last frames are always kept.
  std::vector<double> keep_times;
  /// Five tiles a row: the sheet's five moments side by side.
  SheetOptions sheet_layout = {.downscale = 2, .columns = 5};
  /// The fewest tiles a contact sheet shows: when the run's moments (start, first braking,
  /// reveal, closest approach, end) are fewer — an event that did not happen, or two on one
  /// frame — spare frames fill it, evenly spread over the run (ClipRecorder::SheetFrames).
  int sheet_min_tiles = 5;
};

/// Validates options for a recording: fps range, even size for an MP4, at least one output.
/// Throws std::invalid_argument naming the option (--fps, --size, ...). No GL, no ffmpeg.
void ValidateClipOptions(const ClipOptions& options);

/// What a finished recording holds.
struct ClipSummary {
  std::int64_t frames = 0;      ///< frames in the clip / directory: ceil(t_end · fps)
  double duration_s = 0.0;      ///< frames / fps
  std::int64_t rendered = 0;    ///< frames rendered (one more when t_end is on a frame time)
  std::string gl;               ///< GlContext::description()
  long long dropped_geoms = 0;  ///< overlay segments that did not fit (SceneRenderer)
};

/// One recording of one model. Not copyable or movable.
class ClipRecorder final {
 public:
  /// Validates the options, checks ffmpeg (when an MP4 is asked for), makes the GL context
  /// and renderer, and starts the sinks; all before the first physics step, so a missing
  /// ffmpeg or GL costs no simulation. Throws std::invalid_argument, FfmpegUnavailable,
  /// GlUnavailable, PngError.
  ClipRecorder(const mjModel& model, double timestep, ClipOptions options);
  /// An unfinished recording is abandoned: no MP4 appears (its temporary file is removed);
  /// PNG frames already written stay.
  ~ClipRecorder();
  ClipRecorder(const ClipRecorder&) = delete;
  ClipRecorder& operator=(const ClipRecorder&) = delete;

  /// True when a frame belongs to the physics step at sim time t.
  bool FrameDue(double t) const;

  /// Call at t = 0 after the reset and after every physics step, with the state and the
  /// overlays as they are now (read only when a frame is due). Renders the frames due at
  /// this step and hands the previous one to the sinks; returns true if it rendered.
  /// Throws EncodeError / PngError from the sinks.
  bool OnPhysicsStep(const mjData& data, double t, const OverlayFrame& overlay);

  /// Keeps the most recently rendered frame for the sheet under `label` (replacing an earlier
  /// one of that label), e.g. "reveal" when the reveal passes, "closest approach" whenever
  /// the clearance reaches a new minimum. Cheap unless a new frame has been rendered since.
  void KeepFrame(const std::string& label);

  /// Ends the recording at sim time t_end: writes the last frame if it starts before t_end,
  /// closes the sinks (renaming the MP4 into place) and writes the sheet. Throws
  /// EncodeError / PngError; after it, the recorder takes no more frames.
  ClipSummary Finish(double t_end);

  /// The kept frames in time order ("start" and "end" included after Finish); for sheets
  /// across runs (ComposeComparisonSheet).
  std::vector<SheetFrame> KeptFrames() const;

  /// The contact sheet's tiles: KeptFrames, and while they are fewer than
  /// options.sheet_min_tiles, the spare frame farthest in time from every tile so far. Spares
  /// are every frame at first, at most kMaxSpares of them: when full, every other one goes
  /// and the stride doubles, so they stay evenly spread over the run however long it is, in
  /// bounded memory.
  std::vector<SheetFrame> SheetFrames() const;

  /// The most spare frames a recording holds for its sheet.
  static constexpr int kMaxSpares = 8;

  const FrameClock& clock() const { return clock_; }
  SceneRenderer& renderer() { return *renderer_; }

 private:
  struct Kept {
    SheetFrame frame;
    std::int64_t index;
  };
  void Keep(const std::string& label);
  void Emit(const Image& frame);

  ClipOptions options_;
  FrameClock clock_;
  std::unique_ptr<GlContext> gl_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::vector<std::unique_ptr<FrameSink>> sinks_;
  std::vector<std::int64_t> keep_frames_;  // frame indices of options.keep_times
  std::int64_t next_frame_ = 0;            // first frame not rendered yet
  std::optional<std::int64_t> pending_;    // index of the frame rendered last, not yet emitted
  Image last_;                             // its pixels
  double last_time_ = 0.0;
  std::int64_t emitted_ = 0;
  std::vector<Kept> kept_;
  std::vector<Kept> spares_;       // evenly spaced frames, for SheetFrames
  std::int64_t spare_stride_ = 1;  // frames between spares
  bool finished_ = false;
};

}  // namespace ddp::twin::render
