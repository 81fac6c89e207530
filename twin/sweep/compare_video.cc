#include "twin/sweep/compare_video.h"

#include <stdexcept>
#include <string>
#include <utility>

#include "twin/clip/clip_session.h"
#include "twin/episode/stop_signals.h"
#include "twin/io/input_error.h"
#include "twin/render/png_io.h"
#include "twin/scenario/truth_text.h"
#include "twin/sweep/sweep_media.h"

namespace ddp::twin {

render::PanelLayout CompareLayout(const render::ClipOptions& clip) {
  try {
    return render::ChoosePanelLayout(clip.render.size,
                                     static_cast<int>(planner::kAllPlanners.size()));
  } catch (const std::invalid_argument& e) {
    throw InputError(e.what());  // it names --size
  }
}

CompareResult RunCompare(const Scenario& scenario, const std::filesystem::path& models_dir,
                         const EpisodeOptions& base, const render::ClipOptions& clip,
                         const std::filesystem::path& video) {
  CompareResult result;
  result.layout = CompareLayout(clip);
  render::ScratchFiles scratch;
  std::vector<std::filesystem::path> panels;
  std::vector<std::string> captions;
  std::vector<render::SheetFrame> times;  // the multi run's key frames, for the sheet
  std::vector<render::SheetRow> rows;
  for (const planner::PlannerKind kind : planner::kAllPlanners) {
    const std::string name = planner::ToString(kind);
    render::ClipOptions o = clip;
    o.mp4 = scratch.Add(video, "panel-" + name, ".mp4");
    panels.push_back(o.mp4);
    captions.push_back(name);
    o.crf = kPanelCrf;
    o.frames_dir.clear();
    o.sheet.clear();
    for (const render::SheetFrame& f : times) o.keep_times.push_back(f.time_s);
    EpisodeOptions opt = base;
    opt.planner = kind;
    ClipSession session(std::move(o),
                        OverlayIdentity{scenario.name, name, TruthText(scenario.TruthMap())});
    session.Attach(&opt);
    ComparePanel panel;
    panel.planner = kind;
    panel.metrics = RunEpisode(scenario, models_dir, opt);
    StopSignals::ThrowIfReceived();  // the run was cut short: no comparison of it
    panel.clip = session.Finish();
    if (!clip.sheet.empty()) {
      const std::vector<render::SheetFrame> kept = session.KeptFrames();
      if (times.empty()) times = kept;  // multi runs first: its moments are the columns
      rows.push_back(RowAtTimes(name, kept, times, clip.fps));
    }
    result.panels.push_back(std::move(panel));
  }
  render::Mp4Options mp4;
  mp4.fps = clip.fps;
  mp4.crf = clip.crf;
  render::StackPanels(panels, captions, result.layout, video, mp4);
  if (!clip.sheet.empty()) {
    render::WritePng(clip.sheet, render::ComposeComparisonSheet(rows, clip.sheet_layout));
  }
  return result;
}

}  // namespace ddp::twin
