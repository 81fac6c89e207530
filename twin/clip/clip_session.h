#pragma once

/// @file
/// A clip of one episode, recorded while it simulates: the command-line options parsed into
/// render::ClipOptions, the checks that must pass before a run starts (ffmpeg, GL, output
/// directories), and the episode hooks that feed a render::ClipRecorder: frames at their
/// exact times (on_step), overlays from the typed plan (on_stack, OverlayBuilder), the chase
/// camera's focus on the agent that binds the followed branch (ConflictFocus), and the
/// sheet's key frames (start, the first braking, the reveal, the closest approach, the end;
/// spare frames spread over the run stand in for one that does not happen). The hooks only
/// read the run, so its metrics and plans are the same bits as without a clip.
///
/// The first braking: the first planning cycle whose followed branch's acceleration one step
/// ahead (the command the plan starts with) is at most −kFirstBrakingMps2.

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "twin/clip/conflict_focus.h"
#include "twin/clip/overlay_builder.h"
#include "twin/episode/episode.h"
#include "twin/episode/reveal_detector.h"
#include "twin/io/input_error.h"
#include "twin/render/clip_recorder.h"

namespace ddp::twin {

/// How hard a plan must start braking to be the sheet's "first braking" (m/s²): well above
/// the tracking's small corrections, below any deliberate slowing for an agent.
inline constexpr double kFirstBrakingMps2 = 0.5;

/// The clip options as the command line spells them (empty paths: not asked for).
struct ClipRequest {
  std::string clip;    ///< --clip FILE.mp4
  std::string frames;  ///< --frames DIR (numbered PNGs)
  std::string sheet;   ///< --sheet FILE.png (contact sheet of the key frames)
  std::string size = "640x480";
  std::string fps = "30";
  std::string camera = "chase";
  std::string quality = "fast";
  std::string overlay = "all";
  std::string gl = "egl";

  /// Whether any output was asked for (otherwise a run renders nothing and loads no GL).
  bool Any() const { return !clip.empty() || !frames.empty() || !sheet.empty(); }
};

/// Parses and validates every option; throws InputError with one line naming the option
/// (`--fps 0: ...`). Touches no file, GL or ffmpeg.
render::ClipOptions ParseClipRequest(const ClipRequest& request);

/// What must hold before a run with a clip starts: the output directories exist, ffmpeg
/// with libx264 runs (for an MP4), --frames is a new or an empty folder (frames never replace
/// files of an earlier run), the fonts open and a GL context of the backend can be made.
/// Throws InputError (a missing directory, naming the option), render::FfmpegUnavailable,
/// render::FontUnavailable (naming the file) or render::GlUnavailable, each with one line.
/// Writes nothing.
void PreflightClip(const render::ClipOptions& options);

/// Records one episode. Attach before RunEpisode, Finish after it; not copyable.
class ClipSession final {
 public:
  ClipSession(render::ClipOptions options, OverlayIdentity identity);
  ~ClipSession();
  ClipSession(const ClipSession&) = delete;
  ClipSession& operator=(const ClipSession&) = delete;

  /// Adds the clip's on_step and on_stack hooks to `episode` (after any already set). The
  /// recorder (GL context, ffmpeg) starts at the first on_step, before the first physics step.
  void Attach(EpisodeOptions* episode);

  /// Ends the recording at the last physics step's time: closes the MP4 (renamed into place)
  /// and writes the sheet. Throws std::logic_error when the episode never ran.
  render::ClipSummary Finish();

  /// The key frames in time order (valid after Finish): for comparison sheets.
  std::vector<render::SheetFrame> KeptFrames() const;

  /// Sim time of the reveal (twin/episode/reveal_detector.h); NaN when there was none.
  double reveal_s() const {
    return reveal_.reveal_s().value_or(std::numeric_limits<double>::quiet_NaN());
  }

 private:
  void OnStep(const World& world, double t);
  void OnStack(const planner::AutonomyStack& stack, double t);

  render::ClipOptions options_;
  OverlayBuilder overlay_;
  ConflictFocus focus_;  ///< the agent the chase camera keeps in view
  std::unique_ptr<render::ClipRecorder> recorder_;
  double t_last_ = 0.0;
  double min_clearance_ = std::numeric_limits<double>::infinity();
  RevealDetector reveal_;
  bool reveal_pending_ = false;  ///< the reveal's key frame is the next rendered one
  bool braked_ = false;          ///< a plan has braked (the "first braking" key frame is taken)
  bool braking_pending_ = false;  ///< the first braking's key frame is the next rendered one
};

}  // namespace ddp::twin
