#include "twin/render/panel_video.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "twin/render/png_io.h"
#include "twin/render/subprocess.h"
#include "twin/render/text.h"
#include "twin/render/text_layer.h"

namespace ddp::twin::render {
namespace {

std::string Num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

std::string LastLine(const std::filesystem::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last.empty() ? "no message" : last;
}

// the caption's corner margin and text scale for a panel of this height
// the caption's text a little larger than the HUD's, so each panel reads as its planner's
int CaptionPixels(int panel_height) { return TextPixels(panel_height) * 5 / 4; }

// ffmpeg's filter graph: each panel with its caption overlaid at its top centre, clear of the
// HUD's blocks in the corners (the still image repeats to the panel's end), then the panels
// stacked; a stacked input that ends holds its last frame
std::string FilterGraph(int panels, const PanelLayout& layout, int margin) {
  std::string graph, stack;
  for (int i = 0; i < panels; ++i) {
    const std::string p = "[p" + std::to_string(i) + "]";
    graph += "[" + std::to_string(i) + ":v][" + std::to_string(panels + i) +
             ":v]overlay=x=(main_w-overlay_w)/2:y=" + std::to_string(margin) +
             ":eof_action=repeat" + p + ";";
    stack += p;
  }
  if (panels == 1) return graph + "[p0]null[v]";
  return graph + stack + (layout.side_by_side ? "hstack" : "vstack") +
         "=inputs=" + std::to_string(panels) + "[v]";
}

}  // namespace

PanelLayout ChoosePanelLayout(FrameSize panel, int panels) {
  if (panels < 1) throw std::invalid_argument("ChoosePanelLayout: no panels");
  if (panel.width * panels <= kMaxVideoSide) {
    return {true, panel.width * panels, panel.height};
  }
  if (panel.height * panels <= kMaxVideoSide) {
    return {false, panel.width, panel.height * panels};
  }
  throw std::invalid_argument("--size: " + std::to_string(panel.width) + "x" +
                              std::to_string(panel.height) + ": " + std::to_string(panels) +
                              " panels fit neither side by side nor stacked within " +
                              std::to_string(kMaxVideoSide) + " px");
}

ScratchFiles::~ScratchFiles() {
  std::error_code ec;
  for (const std::filesystem::path& p : paths_) std::filesystem::remove(p, ec);
}

std::filesystem::path ScratchFiles::Add(const std::filesystem::path& beside,
                                        const std::string& what, const std::string& extension) {
  static std::atomic<int> counter{0};
  const std::filesystem::path dir =
      beside.parent_path().empty() ? std::filesystem::path(".") : beside.parent_path();
  paths_.push_back(dir / ("." + beside.filename().string() + "." + what + "-" +
                          std::to_string(getpid()) + "-" + std::to_string(counter++) + extension));
  return paths_.back();
}

Image PanelCaption(const std::string& text, int panel_height) {
  const int px = CaptionPixels(panel_height), pad = px / 3;
  Font font(SansFontPath());
  // even sizes: overlaid on a 4:2:0 frame the box edges stay sharp
  const int w = (font.Width(text, px) + 2 * pad + 1) / 2 * 2;
  const int h = (font.LineHeight(px) + 2 * pad + 1) / 2 * 2;
  Image caption(w, h, 20, 20, 24);
  font.Draw(text, pad, pad, px, Rgba{0.94f, 0.94f, 0.94f, 1.0f}, &caption);
  return caption;
}

void StackPanels(const std::vector<std::filesystem::path>& inputs,
                 const std::vector<std::string>& captions, const PanelLayout& layout,
                 const std::filesystem::path& target, const Mp4Options& options) {
  if (inputs.empty() || inputs.size() != captions.size()) {
    throw std::invalid_argument("StackPanels: one caption per input, at least one input");
  }
  const std::filesystem::path ffmpeg = options.ffmpeg.empty() ? CheckFfmpeg() : options.ffmpeg;
  const int panels = static_cast<int>(inputs.size());
  const int panel_height = layout.side_by_side ? layout.height : layout.height / panels;
  ScratchFiles scratch;
  std::vector<std::string> args = {ffmpeg.string(), "-hide_banner", "-loglevel", "error", "-y"};
  for (const std::filesystem::path& in : inputs) {
    args.insert(args.end(), {"-i", in.string()});
  }
  for (const std::string& text : captions) {
    const std::filesystem::path png = scratch.Add(target, "caption", ".png");
    WritePng(png, PanelCaption(text, panel_height));
    args.insert(args.end(), {"-i", png.string()});
  }
  const std::filesystem::path temp = scratch.Add(target, "tmp", "");
  const std::filesystem::path log = scratch.Add(target, "tmp", ".log");
  args.insert(args.end(),
              {"-filter_complex", FilterGraph(panels, layout, CaptionPixels(panel_height) / 2),
               "-map", "[v]", "-r", Num(options.fps)});
  const std::vector<std::string> output = X264OutputArgs(options, temp);
  args.insert(args.end(), output.begin(), output.end());
  SpawnOptions spawn;
  spawn.stderr_file = log;
  int rc = -1;
  try {
    rc = RunProgram(args, spawn);
  } catch (const SpawnError&) {
    throw FfmpegUnavailable(ffmpeg.string() + " cannot be started");
  }
  if (rc != 0) {
    throw EncodeError(target.string() + ": ffmpeg failed (exit " + std::to_string(rc) +
                      "): " + LastLine(log));
  }
  std::error_code ec;
  std::filesystem::rename(temp, target, ec);
  if (ec) throw EncodeError(target.string() + ": cannot rename the composed clip into place");
}

}  // namespace ddp::twin::render
