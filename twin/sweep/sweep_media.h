#pragma once

/// @file
/// `twin sweep --media DIR`: a clip and a contact sheet per scenario × truth × planner, and
/// per scenario × truth one comparison sheet with the planners one row each at the same sim
/// times. The times are the multi run's key frames (start, the reveal, the closest approach,
/// the end): EnumerateSweep runs multi first in every group, and the other planners' clips
/// keep their frames at those times. A planner whose run ended before a time shows its last
/// frame there. Per scenario × truth also one video of the three planners' clips side by side
/// (render::StackPanels: the same sim time in every panel, each captioned with its planner).
/// A group is compared only when all its planners ran in this process (a sharded sweep may
/// split one).

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "twin/clip/clip_session.h"
#include "twin/render/contact_sheet.h"
#include "twin/sweep/sweep.h"

namespace ddp::twin {

/// The media of one sweep. Begin and End around each case's RunEpisode, in sweep order.
class SweepMedia final {
 public:
  /// `base` carries the render options (size, camera, ...); its outputs are set per case.
  /// The directory is created if missing.
  SweepMedia(std::filesystem::path dir, render::ClipOptions base);

  /// The session recording this case (attach it to the case's EpisodeOptions).
  std::unique_ptr<ClipSession> Begin(const SweepCase& c) const;
  /// Finishes the case's recording; once every planner of its group has run, writes the
  /// group's comparison sheet.
  void End(const SweepCase& c, ClipSession& session);

  /// File stem of a case: "<scenario>__<truth>__<planner>" ('=' → '-', ',' → '+').
  static std::string Stem(const SweepCase& c);
  /// The comparison sheet of a case's group.
  std::filesystem::path ComparisonPath(const SweepCase& c) const;
  /// The comparison video of a case's group ("<scenario>__<truth>__compare.mp4").
  std::filesystem::path ComparisonVideoPath(const SweepCase& c) const;

 private:
  struct Group {
    std::vector<render::SheetFrame> times;  // the multi run's key frames
    std::vector<render::SheetRow> rows;     // one per planner that ran
    std::vector<std::filesystem::path> clips;  // their MP4s, in the same order
    std::vector<std::string> planners;
  };
  static std::string GroupKey(const SweepCase& c);

  std::filesystem::path dir_;
  render::ClipOptions base_;
  std::map<std::string, Group> groups_;
};

/// A comparison row: for each reference frame, the frame of `frames` nearest its time
/// (within half a frame at `fps`), else the last frame of `frames` (its run had ended),
/// labelled with the reference's label.
render::SheetRow RowAtTimes(std::string title, const std::vector<render::SheetFrame>& frames,
                            const std::vector<render::SheetFrame>& reference, double fps);

}  // namespace ddp::twin
