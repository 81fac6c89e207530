#include "twin/record/replay_command.h"

#include <cstddef>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "planner/core/planning_problem.h"
#include "twin/episode/episode.h"
#include "twin/io/input_error.h"
#include "twin/io/model_paths.h"
#include "twin/io/number_format.h"
#include "twin/io/output_files.h"
#include "twin/record/record_reader.h"
#include "twin/record/replay.h"
#include "twin/render/gl_context.h"
#include "twin/render/mp4_encoder.h"
#include "twin/scenario/truth_text.h"
#include "twin/world/world.h"

namespace ddp::twin {

namespace {

// a value exactly: 17 significant digits read back as the same double
std::string Exact(double v) { return FormatGeneral(v, 17); }

std::string Describe(const ReplayDifference& d) {
  return "tick " + std::to_string(d.tick) + " (t = " + FormatFixed(d.t, 3) + " s, line " +
         std::to_string(d.line) + "): " + d.field + " recorded " + Exact(d.recorded) +
         ", replayed " + Exact(d.replayed);
}

// Draws the recorded run: the world posed as the record's truth lines say, frame hooks as an
// episode calls them (t = 0 before the first tick; after each tick, its end).
class ReplayDrawing final {
 public:
  ReplayDrawing(const Record& record, const Scenario& sc, const std::filesystem::path& models,
                ClipSession& clip)
      : record_(record), world_(models, sc.scene_file, sc.Bodies()) {
    clip.Attach(&hooks_);
    if (record.truth.empty()) {
      throw InputError(record.header.scenario_file + ": the record has no truth lines to draw");
    }
    Pose(0);
    hooks_.on_step(world_, record.truth[0].t);
  }

  void OnTick(const planner::AutonomyStack& stack, const RecordTick& tick) {
    hooks_.on_stack(stack, tick.input.now);
    // the truth after this tick: the next sample (a cut record may lack it)
    if (next_ < record_.truth.size()) {
      Pose(next_);
      hooks_.on_step(world_, record_.truth[next_].t);
      ++next_;
    }
  }

 private:
  void Pose(std::size_t i) {
    const RecordTruth& s = record_.truth[i];
    world_.PlaceEgo(s.ego, s.ego_speed, s.ego_steering);
    for (std::size_t a = 0; a < s.agents.size(); ++a) {
      world_.SetAgentPose(static_cast<int>(a), s.agents[a]);
    }
  }

  const Record& record_;
  World world_;
  EpisodeOptions hooks_;  // only the clip's hooks, called here instead of by an episode
  std::size_t next_ = 1;
};

}  // namespace

int RunReplay(const ReplayRequest& request, std::ostream& out, std::ostream& err) {
  std::optional<planner::PlannerKind> swap;
  if (!request.planner.empty()) {
    swap = planner::PlannerKindFromString(request.planner);
    if (!swap) {
      throw InputError("--planner " + request.planner + ": must be " +
                       planner::kPlannerKindChoices);
    }
  }
  render::ClipOptions clip_options = ParseClipRequest(request.clip);
  OutputFiles outputs;
  const ClipRequest& cr = request.clip;
  if (!cr.clip.empty()) outputs.AddWrittenElsewhere("--clip", cr.clip);
  if (!cr.sheet.empty()) outputs.AddWrittenElsewhere("--sheet", cr.sheet);
  if (!cr.frames.empty()) outputs.Reserve("--frames", cr.frames, true);
  outputs.AddInput("the record", request.record);
  const Record record = ReadRecord(request.record);
  const std::filesystem::path models = ModelsDir();
  const Scenario sc = RecordedScenario(record.header, models);
  // the same planner as recorded is no swap: its commands must be the same
  if (swap && planner::ToString(*swap) == record.header.planner) swap.reset();
  const std::string planner_name = swap ? planner::ToString(*swap) : record.header.planner;

  std::unique_ptr<ClipSession> clip;
  std::unique_ptr<ReplayDrawing> drawing;
  outputs.Begin();
  if (cr.Any()) {
    if (!cr.clip.empty()) clip_options.mp4 = outputs.TemporaryOf("--clip");
    if (!cr.sheet.empty()) clip_options.sheet = outputs.TemporaryOf("--sheet");
    try {
      PreflightClip(clip_options);
    } catch (const std::runtime_error& e) {  // FfmpegUnavailable, GlUnavailable
      throw InputError(std::string(cr.clip.empty() ? "--gl: " : "--clip: ") + e.what());
    }
    clip = std::make_unique<ClipSession>(
        clip_options, OverlayIdentity{sc.name, planner_name, TruthText(sc.TruthMap())});
    drawing = std::make_unique<ReplayDrawing>(record, sc, models, *clip);
  }
  const ReplayResult r = Replay(record, models, swap,
                                [&drawing](const planner::AutonomyStack& s, const RecordTick& t) {
                                  if (drawing) drawing->OnTick(s, t);
                                });

  out << "record        " << request.record << ": " << record.header.scenario_file << ", planner "
      << record.header.planner << ", bridge " << record.header.bridge << ", seed "
      << record.header.seed << "\n"
      << "              " << record.lines << " lines: " << record.ticks.size() << " ticks, "
      << record.plans << " plans, " << record.frames_out << " frames out, " << record.frames_in
      << " in; " << (record.ended ? "the run's end line" : "no end line (the run did not finish)");
  if (record.cut_bytes > 0) {
    out << "; a cut last line (" << record.cut_bytes << " bytes) dropped";
  }
  out << "\n"
      << "replayed      " << r.ticks << " ticks, to t = " << FormatFixed(r.last_t, 3) << " s\n";
  if (clip) {
    const render::ClipSummary s = clip->Finish();
    out << "clip          " << s.frames << " frames at " << FormatFixed(clip_options.fps, 0)
        << " fps (" << FormatFixed(s.duration_s) << " s) by " << s.gl << "\n";
  }
  outputs.Commit();
  if (swap) {
    out << "planner       " << planner_name << " instead of " << record.header.planner << ": "
        << r.differing << " of " << r.ticks << " commands differ";
    if (r.first) {
      out << "; the first at " << Describe(*r.first) << "; the largest by "
          << FormatGeneral(r.max_speed_diff) << " m/s in speed, "
          << FormatGeneral(r.max_steering_diff) << " rad in steering";
    }
    out << "\n";
    return 0;
  }
  if (r.first) {
    err << "twin: replay differs from the record at " << Describe(*r.first) << " (" << r.differing
        << " of " << r.ticks << " commands differ)\n";
    return 1;
  }
  out << "commands      all " << r.ticks << " the same as recorded, bit for bit\n";
  return 0;
}

}  // namespace ddp::twin
