#include "twin/sweep/sweep_media.h"

#include <cmath>
#include <utility>

#include "twin/clip/area_of_interest.h"
#include "twin/io/safe_name.h"
#include "twin/render/panel_video.h"
#include "twin/render/png_io.h"
#include "twin/scenario/truth_text.h"

namespace ddp::twin {

namespace {

namespace fs = std::filesystem;

// the planners a group compares, in EnumerateSweep's order (multi first: it picks the times)
constexpr size_t kPlannersPerGroup = planner::kAllPlanners.size();

std::string TruthSpelling(const Scenario& sc) {
  std::string s;
  for (const auto& [agent, future] : sc.TruthMap()) {
    s += (s.empty() ? "" : "+") + agent + "-" + future;
  }
  return s.empty() ? "none" : s;
}

}  // namespace

SweepMedia::SweepMedia(fs::path dir, render::ClipOptions base)
    : dir_(std::move(dir)), base_(std::move(base)) {
  fs::create_directories(dir_);
}

std::string SweepMedia::Stem(const SweepCase& c) {
  return c.scenario.name + "__" + TruthSpelling(c.scenario) + "__" + planner::ToString(c.planner);
}

std::string SweepMedia::GroupKey(const SweepCase& c) {
  return c.scenario.name + "__" + TruthSpelling(c.scenario);
}

fs::path SweepMedia::ComparisonPath(const SweepCase& c) const {
  return PathInside(dir_, GroupKey(c) + "__compare.png");
}

fs::path SweepMedia::ComparisonVideoPath(const SweepCase& c) const {
  return PathInside(dir_, GroupKey(c) + "__compare.mp4");
}

std::unique_ptr<ClipSession> SweepMedia::Begin(const SweepCase& c) const {
  render::ClipOptions o = base_;
  // a name is data (FORMATS.md §3): the files stay in the media folder
  o.mp4 = PathInside(dir_, Stem(c) + ".mp4");
  o.sheet = PathInside(dir_, Stem(c) + ".png");
  o.frames_dir.clear();
  FrameScenario(c.scenario, &o);
  if (const auto g = groups_.find(GroupKey(c)); g != groups_.end()) {
    for (const render::SheetFrame& f : g->second.times) o.keep_times.push_back(f.time_s);
  }
  return std::make_unique<ClipSession>(
      std::move(o), OverlayIdentity{c.scenario.name, planner::ToString(c.planner),
                                    TruthText(c.scenario.TruthMap())});
}

void SweepMedia::End(const SweepCase& c, ClipSession& session) {
  session.Finish();
  Group& g = groups_[GroupKey(c)];
  const std::vector<render::SheetFrame> frames = session.KeptFrames();
  if (g.rows.empty() && c.planner != planner::PlannerKind::kMulti) return;  // shard split it
  if (g.rows.empty()) g.times = frames;
  g.rows.push_back(RowAtTimes(planner::ToString(c.planner), frames, g.times, base_.fps));
  g.clips.push_back(PathInside(dir_, Stem(c) + ".mp4"));
  g.planners.emplace_back(planner::ToString(c.planner));
  if (g.rows.size() == kPlannersPerGroup) {
    render::WritePng(ComparisonPath(c), render::ComposeComparisonSheet(g.rows, base_.sheet_layout));
    // the cases' own clips, composed: no run is rendered twice
    render::Mp4Options mp4;
    mp4.fps = base_.fps;
    mp4.crf = base_.crf;
    render::StackPanels(
        g.clips, g.planners,
        render::ChoosePanelLayout(base_.render.size, static_cast<int>(kPlannersPerGroup)),
        ComparisonVideoPath(c), mp4);
    groups_.erase(GroupKey(c));  // its frames are written: free them
  }
}

render::SheetRow RowAtTimes(std::string title, const std::vector<render::SheetFrame>& frames,
                            const std::vector<render::SheetFrame>& reference, double fps) {
  render::SheetRow row{std::move(title), {}};
  if (frames.empty()) return row;
  for (const render::SheetFrame& ref : reference) {
    const render::SheetFrame* pick = &frames.back();
    for (const render::SheetFrame& f : frames) {
      if (std::abs(f.time_s - ref.time_s) <= 0.5 / fps) {
        pick = &f;
        break;
      }
    }
    row.frames.push_back({pick->image, pick->time_s, ref.label});
  }
  return row;
}

}  // namespace ddp::twin
