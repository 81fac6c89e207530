#pragma once

/// @file
/// The three planners in one video: `twin run SCENARIO --compare --clip FILE.mp4` runs the
/// scenario with multi, most_likely and conservative under the same truth and seed, one
/// after another, each recorded by the ClipSession a single `--clip` run uses into a panel
/// MP4 beside the target, then composes the panels side by side (render::StackPanels, each
/// captioned with its planner). Memory stays that of one single-clip run: a run keeps only
/// its current frame, the panels wait on disk as H.264 (crf kPanelCrf, about 1/30 of raw
/// frames), and the composition streams them a frame at a time. The panels are removed on
/// every exit (render::ScratchFiles), a stop signal's unwinding included. Each panel is the
/// single run's recording, so a panel has the single run's frames at the single run's sim
/// times, and each run's metrics are the single run's bits.

#include <filesystem>
#include <vector>

#include "twin/episode/episode.h"
#include "twin/render/clip_recorder.h"
#include "twin/render/panel_video.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {

/// x264 quality of the panel temporaries: near lossless, so the composed video (encoded at
/// the clip's own crf) loses no more than a single clip does.
inline constexpr int kPanelCrf = 12;

/// One planner's run of a comparison.
struct ComparePanel {
  planner::PlannerKind planner = planner::PlannerKind::kMulti;
  RunMetrics metrics;
  render::ClipSummary clip;
};

/// What a comparison made.
struct CompareResult {
  std::vector<ComparePanel> panels;  ///< in planner::kAllPlanners order (left to right)
  render::PanelLayout layout;
};

/// The layout of a comparison of `clip`'s frame size (three panels); throws InputError
/// naming --size when three panels fit neither side by side nor stacked.
render::PanelLayout CompareLayout(const render::ClipOptions& clip);

/// Runs `scenario` with every planner under `base` (its planner replaced; its on_step and
/// on_stack hooks kept), each recorded with `clip`'s render options, and writes the composed
/// MP4 to `video`; when clip.sheet is set, also a comparison sheet there (one row per planner
/// at the multi run's key frames, as `sweep --media`'s). clip.mp4 and clip.frames_dir are
/// ignored. A stop signal ends the run in progress (base.stop) and then throws StopRequested:
/// nothing is written. Throws as RunEpisode, ClipSession and render::StackPanels do.
CompareResult RunCompare(const Scenario& scenario, const std::filesystem::path& models_dir,
                         const EpisodeOptions& base, const render::ClipOptions& clip,
                         const std::filesystem::path& video);

}  // namespace ddp::twin
