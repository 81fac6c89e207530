#pragma once

/// @file
/// Several clips of one size shown as one video (`twin run --compare`, `twin sweep --media`):
/// the panels side by side, or stacked when the row would be wider than kMaxVideoSide, each
/// with a caption at its top centre. Frame k of the result shows frame k of every
/// panel, so every panel is at the same sim time; a panel whose clip has ended holds its last
/// frame, and the result has as many frames as the longest clip. The composition runs in one
/// ffmpeg process (hstack / vstack, the captions overlaid as still images), started with an
/// argument vector (twin/render/subprocess.h): a frame at a time, so memory does not grow
/// with the clip's length.

#include <filesystem>
#include <string>
#include <vector>

#include "twin/render/mp4_encoder.h"
#include "twin/render/render_options.h"

namespace ddp::twin::render {

/// The widest (and tallest) video a comparison writes (px): --size's own limit.
inline constexpr int kMaxVideoSide = 4096;

/// Where the panels go.
struct PanelLayout {
  bool side_by_side = true;  ///< false: stacked, the first on top
  int width = 0;             ///< of the whole video (px)
  int height = 0;
};

/// `panels` panels of `panel` size: side by side when the row fits kMaxVideoSide, else
/// stacked when the column does. Throws std::invalid_argument naming --size when neither
/// fits (or panels < 1).
PanelLayout ChoosePanelLayout(FrameSize panel, int panels);

/// Files removed when it goes out of scope (on every exit, an exception's included): the
/// temporaries of a composition.
class ScratchFiles final {
 public:
  ScratchFiles() = default;
  ~ScratchFiles();
  ScratchFiles(const ScratchFiles&) = delete;
  ScratchFiles& operator=(const ScratchFiles&) = delete;

  /// A new name ".<stem>.<what>-<pid>-<n><extension>" beside `beside` (not created), removed
  /// with the others.
  std::filesystem::path Add(const std::filesystem::path& beside, const std::string& what,
                            const std::string& extension);

 private:
  std::vector<std::filesystem::path> paths_;
};

/// The caption image of a panel of height `panel_height`: light text on a dark box, scaled
/// with the panel (readable at 240 rows, the same share of the frame at 1080).
Image PanelCaption(const std::string& text, int panel_height);

/// Composes the MP4s `inputs` (one size, one frame rate: options.fps) with their `captions`
/// into the MP4 `target`, laid out as `layout` says (ChoosePanelLayout of their size). The
/// result is encoded as Mp4Encoder encodes (libx264, options.crf, yuv420p, +faststart),
/// written to a temporary beside `target` and renamed onto it once ffmpeg succeeded.
/// Throws std::invalid_argument when inputs and captions differ in number or are empty,
/// EncodeError (ffmpeg's last line of error output) when ffmpeg fails, FfmpegUnavailable
/// when it cannot be started.
void StackPanels(const std::vector<std::filesystem::path>& inputs,
                 const std::vector<std::string>& captions, const PanelLayout& layout,
                 const std::filesystem::path& target, const Mp4Options& options);

}  // namespace ddp::twin::render
