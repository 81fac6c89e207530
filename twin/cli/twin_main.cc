// twin — runs scenarios of the MuJoCo twin with the planner in the loop.
//   twin run SCENARIO.yaml [--planner P] [--truth AGENT=FUTURE]... [--seed N] [--json FILE]
//            [--log FILE] [--solver NAME] [--realtime] [--margin M]
//            [--bridge memory|pty|serial:DEVICE] [--perfect-localisation] [--vesc-latency S]
//            [--vesc-firmware X.YY] [--record FILE] [--localisation udp:HOST:PORT]
//            [--agents udp:HOST:PORT]
//            [--clip FILE.mp4] [--frames DIR] [--sheet FILE.png] [--size WxH] [--fps F]
//            [--camera chase|top|side] [--quality fast|pretty] [--overlay LIST] [--gl egl|osmesa]
//            [--compare]  (with --clip: multi, most_likely and conservative in one video)
//   twin sweep SCENARIO.yaml... [--json FILE] [--shard I/N] [--solver NAME] [--media DIR]
//              [--margin M] [--vesc-firmware X.YY] [--manifest]
//   twin report SCENARIO.yaml... --seeds N --out DIR [--shard I/N] [--solver NAME] [--jobs J]
//               [--noise L,..] [--shift S,..] [--speed K,..] [--latency S,..] [--margin M]
//               [--no-plots] [--manifest]
//   twin report merge --out DIR SHARD_DIR... [--allow-missing]
//   twin sweep merge --json FILE SHARD.json... [--allow-missing]
//   twin replay RECORD [--planner P] [--clip FILE.mp4] [--sheet FILE.png] [--frames DIR] ...
//   twin generate FAMILY.yaml --count N [--seed S] --out DIR
//   twin calibrate --bridge serial:DEVICE|pty [--out FILE] [--yes] [--steps V,..] [--repeats N]
//                  [--hold S] [--max-speed V] [--poll-hz F] [--vesc-latency S]
//                  [--vesc-firmware X.YY]
// Exit status: 0 done (sweep: every expectation held; replay: every command as recorded); 1 a
// sweep expectation failed, a replay differs, a --record write failed, or another failure
// during the run; 2 bad input or usage (one line naming the file and field, the
// option, or the --bridge that cannot be opened or does not answer), found before the run;
// 3 the link to the car was lost during the run (the car was told to brake; the metrics are
// still written); 4 the physics went unstable (one line with the simulated time; nothing is
// written); 5 the controller itself stopped the car during the run (a FW 5.03+ VESC reported
// its command timeout or kill switch; the car was told to brake; the metrics are still
// written); 6 an outside input (--localisation, --agents) went stale during the run (one line
// names it and its age; the car was told to brake; the metrics are still written); 70 an
// internal error, a bug in ddplan (planner/io/exit_status.h); 128 + N the
// command was stopped by signal N (SIGINT, SIGTERM, SIGHUP, SIGQUIT: 130, 143, 129, 131; `run`:
// the car was told to brake, the metrics are still written; `sweep`, `report`: temporaries
// removed, child processes stopped, nothing written). Outputs are written all or nothing and
// never onto an input (twin/io/output_files.h); `report` gives the same status with any --jobs.
// `report merge` and `sweep merge` exit 1 also when runs of the manifest are missing.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "bridge/vesc/vesc_fw_version.h"
#include "planner/io/cli_numbers.h"
#include "planner/io/exit_status.h"
#include "planner/qp/qp_registry.h"
#include "twin/calibrate/calibrate_command.h"
#include "twin/car/car_config.h"
#include "twin/clip/area_of_interest.h"
#include "twin/clip/clip_session.h"
#include "twin/episode/collision_geometry.h"
#include "twin/episode/episode.h"
#include "twin/episode/stop_signals.h"
#include "twin/io/input_error.h"
#include "twin/io/model_paths.h"
#include "twin/io/number_format.h"
#include "twin/io/output_files.h"
#include "twin/io/shard_spec.h"
#include "twin/io/yaml_fields.h"
#include "twin/record/record_writer.h"
#include "twin/record/replay_command.h"
#include "twin/render/gl_context.h"
#include "twin/render/mp4_encoder.h"
#include "twin/render/text.h"
#include "twin/report/command_exit.h"
#include "twin/report/report_command.h"
#include "twin/report/report_merge.h"
#include "twin/report/sweep_merge.h"
#include "twin/scenario/generate_command.h"
#include "twin/scenario/scenario.h"
#include "twin/scenario/scenario_limits.h"
#include "twin/scenario/truth_text.h"
#include "twin/sense/external_feed.h"
#include "twin/sweep/compare_video.h"
#include "twin/sweep/sweep.h"
#include "twin/sweep/sweep_manifest.h"
#include "twin/sweep/sweep_media.h"
#include "twin/sweep/sweep_table.h"

namespace {

using namespace ddp;
using planner::kExitBadInput;
constexpr int kLinkLost = 3;
constexpr int kControllerStopped = 5;
constexpr int kInputStale = 6;

// The car link options of `twin run` (README, "Driving the real car").
struct LinkChoice {
  std::string bridge = "memory";
  bool perfect_localisation = false;
  std::optional<double> vesc_latency;  // unset: the car's calibrated latency
  std::string vesc_firmware;           // the emulated VESC's release; empty: car.yaml's
  twin::ExternalFeedOptions external;  // --localisation, --agents: udp:HOST:PORT or empty
};

// `twin run`'s arguments as typed; validated by Run.
struct RunArgs {
  std::string file, planner_name = "multi", json_out, log_out, margin, record;
  std::vector<std::string> truths;
  std::uint64_t seed_value = 0;
  const CLI::Option* seed_opt = nullptr;  // given?
  const CLI::Option* margin_opt = nullptr;
  bool realtime = false;
  bool compare = false;  // --compare: every planner, one video
  const CLI::Option* planner_opt = nullptr;
  LinkChoice link;
  twin::ClipRequest clip;
};

// `twin sweep`'s arguments as typed; validated by Sweep.
struct SweepArgs {
  std::vector<std::string> files;
  std::string json_out, shard, media_dir, margin, vesc_firmware;
  const CLI::Option* margin_opt = nullptr;
  bool manifest = false;  // --manifest: print the runs, run nothing
};

// --vesc-firmware: the emulated VESC's release, or nothing (car.yaml's) when not given
std::optional<bridge::VescRelease> ParseVescFirmware(const std::string& text) {
  if (text.empty()) return std::nullopt;
  if (const auto release = twin::ParseVescRelease(text)) return release;
  throw twin::InputError("--vesc-firmware " + text +
                         ": must be a VESC firmware release of 3.60 to 7.00, as 6.05");
}

planner::PlannerKind ParsePlanner(const std::string& s) {
  if (const auto kind = planner::PlannerKindFromString(s)) return *kind;
  throw twin::InputError("--planner " + s + ": must be " + planner::kPlannerKindChoices);
}

// "multi|most_likely|conservative", for --help
std::string PlannerChoices() {
  std::string s;
  for (const planner::PlannerKind k : planner::kAllPlanners) {
    s += (s.empty() ? "" : "|") + std::string(planner::ToString(k));
  }
  return s;
}

std::string MarginText(const std::map<std::string, double>& margins) {
  std::string s;
  for (const auto& [a, v] : margins)
    s += (s.empty() ? "" : ", ") + a + " " + twin::FormatFixed(v) + " m";
  return s.empty() ? "-" : s;
}

void PrintSummary(const twin::RunMetrics& m) {
  std::cout << "scenario      " << m.scenario << "\n"
            << "planner       " << m.planner << " (QP backend " << m.solver << ")\n"
            << "bridge        " << m.bridge << "; ego estimate: " << m.estimate << "\n"
            << "truth         " << twin::TruthText(m.truth) << "\n"
            << "collided      "
            << (m.collided ? "YES at " + twin::FormatFixed(*m.first_collision_s) + " s" : "no")
            << "\n"
            << "at fault      "
            << (m.at_fault_collided
                    ? "YES at " + twin::FormatFixed(*m.first_at_fault_collision_s) + " s (" +
                          std::to_string(m.at_fault_collisions) + " agents)"
                    : "no")
            << "\n"
            << "min clearance " << twin::FormatFixed(m.min_clearance_m) << " m\n"
            << "min TTC       "
            << (m.min_time_to_collision_s ? twin::FormatFixed(*m.min_time_to_collision_s) + " s"
                                          : std::string("none"))
            << " (constant velocities, " << twin::FormatFixed(twin::kTimeToCollisionHorizonS, 1)
            << " s ahead)\n"
            << "goal          "
            << (m.reached_goal ? "reached at " + twin::FormatFixed(*m.time_to_goal_s) + " s"
                               : "not reached")
            << " (progress " << twin::FormatFixed(m.progress_m) << " m)\n"
            << "speed         min " << twin::FormatFixed(m.min_speed_mps) << " m/s, max decel "
            << twin::FormatFixed(m.max_decel_mps2) << " m/s² (braking before contact "
            << twin::FormatFixed(m.max_brake_decel_mps2) << "), rms jerk "
            << twin::FormatFixed(m.rms_jerk_mps3) << " m/s³\n"
            << "margins       " << MarginText(m.margins_m) << "\n"
            << "planning      " << m.cycles << " cycles, median "
            << twin::FormatFixed(m.plan_ms.median, 3) << " ms, p95 "
            << twin::FormatFixed(m.plan_ms.p95, 3) << " ms, max "
            << twin::FormatFixed(m.plan_ms.max, 3) << " ms; " << m.fallbacks << " fallbacks, "
            << m.emergencies << " emergencies\n"
            << "time          " << twin::FormatFixed(m.sim_time_s) << " s simulated in "
            << twin::FormatFixed(m.wall_time_s) << " s ("
            << twin::FormatFixed(m.sim_time_s / std::max(m.wall_time_s, 1e-9), 1)
            << "x real time)\n";
  for (const auto& [input, report] : m.external_inputs) {
    std::cout << std::left << std::setw(14) << input << report.source << ": "
              << twin::Describe(report.counts) << "\n";
  }
}

// clips: a missing ffmpeg or GL is a usage error found before the run (exit 2)
void PreflightClip(const twin::render::ClipOptions& options) {
  try {
    twin::PreflightClip(options);
  } catch (const twin::render::FfmpegUnavailable& e) {
    throw twin::InputError(std::string("--clip: ") + e.what());
  } catch (const twin::render::GlUnavailable& e) {
    throw twin::InputError(std::string("--gl: ") + e.what());
  } catch (const twin::render::FontUnavailable& e) {
    throw twin::InputError(std::string("--clip: ") + e.what());
  }
}

void PrintClip(const twin::render::ClipSummary& s, const twin::render::ClipOptions& o) {
  std::cout << "clip          " << s.frames << " frames at " << twin::FormatFixed(o.fps, 0)
            << " fps (" << twin::FormatFixed(s.duration_s) << " s) by " << s.gl << "\n";
}

std::unique_ptr<twin::SweepMedia> MakeSweepMedia(const std::string& dir) {
  const twin::render::ClipOptions base = twin::ParseClipRequest({});
  try {
    twin::render::CheckFfmpeg();
    twin::render::CheckFonts();
    twin::render::ProbeGl(base.gl);
  } catch (const std::runtime_error& e) {  // FfmpegUnavailable, FontUnavailable, GlUnavailable
    throw twin::InputError(std::string("--media: ") + e.what());
  }
  return std::make_unique<twin::SweepMedia>(dir, base);
}

// The one line on stderr of a failed command; control characters escaped (input may hold
// them), so it stays one line.
int Report(const std::string& message, int status) {
  std::cerr << "twin: " << twin::EscapeControl(message) << "\n";
  return status;
}

// --margin M: one safety margin (m) for every agent instead of the scenario's; not given keeps
// them, and given empty is an error like any other non-number.
std::optional<double> ParseMargin(const CLI::Option* given, const std::string& text) {
  if (!*given) return std::nullopt;
  const std::optional<double> v = planner::ParseFiniteDouble(text);  // no NaN, inf, units, ""
  if (!v || *v < 0.0 || *v > twin::scenario_limits::kMaxMargin) {
    throw twin::InputError("--margin" + (text.empty() ? "" : " " + text) +
                           ": must be a number in [0, " +
                           twin::FormatGeneral(twin::scenario_limits::kMaxMargin) + "] (m)");
  }
  return v;
}

// The files a command reads, so that no output is one of them (twin/io/output_files.h): the
// scenarios and the car's model files.
void AddInputs(twin::OutputFiles& outputs, const std::vector<std::string>& scenarios,
               const std::filesystem::path& models) {
  for (const std::string& f : scenarios) outputs.AddInput("the scenario", f);
  outputs.AddInput("the car file", models / "car.yaml");
  outputs.AddInput("the car model", models / "car.xml");
}

twin::Scenario Load(const std::string& file, const std::filesystem::path& models,
                    std::optional<double> margin) {
  twin::Scenario sc = twin::LoadScenario(file, models);
  if (margin) twin::OverrideMargins(sc, *margin);
  return sc;
}

// --compare's options: every planner (so no --planner), one video (--clip; --sheet adds the
// comparison sheet), simulated runs only; each refusal names the option (exit 2)
void CheckCompareOptions(const RunArgs& args, const twin::render::ClipOptions& clip) {
  if (*args.planner_opt) {
    throw twin::InputError("--compare: not with --planner (it runs every planner)");
  }
  if (clip.mp4.empty()) throw twin::InputError("--compare: needs --clip FILE.mp4");
  if (!clip.frames_dir.empty()) {
    throw twin::InputError("--compare: not with --frames (give --clip; --sheet for stills)");
  }
  if (!args.log_out.empty()) {
    throw twin::InputError("--compare: not with --log (three runs: log each with --planner)");
  }
  if (!args.record.empty()) {
    throw twin::InputError("--compare: not with --record (three runs: record each with --planner)");
  }
  if (!args.link.external.localisation.empty() || !args.link.external.agents.empty()) {
    throw twin::InputError(
        "--compare: not with --localisation or --agents (outside inputs feed one live run)");
  }
  if (args.link.bridge.rfind("serial", 0) == 0) {
    throw twin::InputError("--compare: not with --bridge " + args.link.bridge +
                           " (a real car drives one run)");
  }
  twin::CompareLayout(clip);  // three panels of --size fit
}

// twin run --compare: the three runs' summaries, their metrics as a list (--json), one video
int RunCompare(const twin::Scenario& sc, const std::filesystem::path& models,
               const twin::EpisodeOptions& opt, const twin::render::ClipOptions& clip,
               twin::OutputFiles& outputs, bool json) {
  PreflightClip(clip);
  const twin::CompareResult r =
      twin::RunCompare(sc, models, opt, clip, outputs.TemporaryOf("--clip"));
  nlohmann::json all = nlohmann::json::array();
  for (const twin::ComparePanel& p : r.panels) {
    PrintSummary(p.metrics);
    PrintClip(p.clip, clip);
    std::cout << "\n";
    all.push_back(twin::ToJson(p.metrics));
  }
  std::cout << "compare       " << r.layout.width << "x" << r.layout.height << " ("
            << (r.layout.side_by_side ? "side by side" : "stacked") << ")\n";
  if (json) outputs.Stream("--json") << all.dump(2) << "\n";
  outputs.Commit();
  return 0;
}

int Run(const RunArgs& args, const std::string& solver, const twin::StopSignals& stop_signals) {
  const std::string& file = args.file;
  const std::string& planner_name = args.planner_name;
  const std::string& json_out = args.json_out;
  const std::string& log_out = args.log_out;
  const twin::ClipRequest& clip_request = args.clip;
  const LinkChoice& link = args.link;
  const planner::PlannerKind planner_kind = ParsePlanner(planner_name);  // usage before input
  const std::optional<double> margin = ParseMargin(args.margin_opt, args.margin);
  twin::render::ClipOptions clip_options = twin::ParseClipRequest(clip_request);
  if (args.compare) CheckCompareOptions(args, clip_options);
  // every output path before the run: all of them written, or none (the clip and the sheet
  // too; --frames is a directory, filled frame by frame: checked only)
  twin::OutputFiles outputs;
  if (!json_out.empty()) outputs.Add("--json", json_out);
  if (!log_out.empty()) outputs.Add("--log", log_out);
  // written in place as the run goes (twin/record/record_writer.h): checked here only
  if (!args.record.empty()) outputs.Reserve("--record", args.record, false);
  if (!clip_request.clip.empty()) outputs.AddWrittenElsewhere("--clip", clip_request.clip);
  if (!clip_request.sheet.empty()) outputs.AddWrittenElsewhere("--sheet", clip_request.sheet);
  if (!clip_request.frames.empty()) outputs.Reserve("--frames", clip_request.frames, true);
  const std::filesystem::path models = twin::ModelsDir();
  AddInputs(outputs, {file}, models);
  twin::Scenario sc = Load(file, models, margin);
  outputs.AddInput("the scene file", sc.scene_file);
  twin::FrameScenario(sc, &clip_options);  // the top camera's area
  for (const std::string& t : args.truths) {
    const size_t eq = t.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == t.size()) {
      throw twin::InputError("--truth " + t + ": expected AGENT=FUTURE");
    }
    try {
      twin::OverrideTruth(sc, t.substr(0, eq), t.substr(eq + 1));
    } catch (const twin::InputError& e) {
      throw twin::InputError(file + ": --truth " + t + ": " + e.what());
    }
  }
  twin::EpisodeOptions opt;
  opt.planner = planner_kind;
  opt.solver = solver;
  if (*args.seed_opt) opt.seed = args.seed_value;
  opt.realtime = args.realtime;
  opt.bridge = twin::BridgeSpec::Parse(link.bridge);
  opt.perfect_localisation = link.perfect_localisation;
  opt.vesc.actuation_latency = link.vesc_latency;
  opt.vesc.release = ParseVescFirmware(link.vesc_firmware);
  // outside inputs: bound before the run (a bad spec or a port in use is exit 2); they come
  // in real seconds, so the run is paced by the wall clock as a real car's is
  std::unique_ptr<twin::ExternalFeed> feed;
  if (link.external.Any()) {
    std::vector<std::string> names;
    for (const twin::ScenarioAgent& a : sc.agents) names.push_back(a.name);
    feed = std::make_unique<twin::ExternalFeed>(link.external, std::move(names));
    opt.realtime = true;
    opt.amend_input = [&feed](double now, planner::TickInput& in) { feed->Amend(now, in); };
  }
  outputs.Begin();  // the temporary files: a folder that cannot be written fails here
  // the recorder writes the clip and the sheet into their temporaries; Commit renames them
  if (!clip_request.clip.empty()) clip_options.mp4 = outputs.TemporaryOf("--clip");
  if (!clip_request.sheet.empty()) clip_options.sheet = outputs.TemporaryOf("--sheet");
  if (!log_out.empty()) {
    std::ostream& log = outputs.Stream("--log");
    opt.on_plan = [&log](const nlohmann::json& plan, double t) {
      nlohmann::json line = plan;
      line["t"] = t;
      log << line.dump() << "\n";
    };
  }
  // a stop signal brakes the car and ends the run as a lost link does, outputs written
  // (--compare: nothing written, the comparison is incomplete); stale outside inputs brake it
  // the same way (exit 6; --compare takes none)
  opt.stop = [&stop_signals, &feed]() -> std::optional<std::string> {
    if (std::optional<std::string> why = stop_signals.StopReason()) return why;
    if (feed) return feed->stale();
    return std::nullopt;
  };
  if (args.compare) return RunCompare(sc, models, opt, clip_options, outputs, !json_out.empty());
  // a clip: ffmpeg and GL checked before the run; the recording only reads it
  std::unique_ptr<twin::ClipSession> clip;
  if (clip_request.Any()) {
    PreflightClip(clip_options);
    clip = std::make_unique<twin::ClipSession>(
        clip_options, twin::OverlayIdentity{sc.name, planner_name, twin::TruthText(sc.TruthMap())});
    clip->Attach(&opt);
  }
  std::unique_ptr<twin::RecordWriter> record;
  if (!args.record.empty()) {
    record = std::make_unique<twin::RecordWriter>(
        args.record, twin::RecordHeaderFor(file, sc, opt, margin, link.vesc_firmware, models));
    record->Attach(&opt);
  }
  twin::RunMetrics m = twin::RunEpisode(sc, models, opt);
  if (feed) m.external_inputs = feed->Report();
  if (feed && feed->localisation_endpoint()) {  // the twin's own localisation was replaced
    m.estimate = "odometry + localisation from " + feed->localisation_endpoint()->ToString();
  }
  if (record) record->End(m);
  PrintSummary(m);
  for (const auto& [fault, replies] : m.vesc_faults) {
    std::cerr << "twin: the VESC reported " << fault << " in " << replies << " replies\n";
  }
  if (clip) PrintClip(clip->Finish(), clip_options);
  if (!json_out.empty()) outputs.Stream("--json") << twin::ToJson(m).dump(2) << "\n";
  outputs.Commit();
  if (record && record->error()) std::cerr << "twin: " << *record->error() << "\n";
  const std::optional<std::string> stopped = stop_signals.StopReason();
  if (stopped && m.link_lost == stopped) {
    std::cerr << "twin: " << *stopped << " at " << twin::FormatFixed(m.sim_time_s)
              << " s (brake commanded)\n";
    return planner::kExitSignalBase + stop_signals.received();
  }
  if (feed && m.link_lost && m.link_lost == feed->stale()) {
    std::cerr << "twin: " << *m.link_lost << " at " << twin::FormatFixed(m.sim_time_s)
              << " s (brake commanded)\n";
    return kInputStale;
  }
  if (m.link_lost && m.controller_stop) {
    std::cerr << "twin: the controller stopped the car at " << twin::FormatFixed(m.sim_time_s)
              << " s: " << *m.link_lost << " (brake commanded)\n";
    return kControllerStopped;
  }
  if (m.link_lost) {
    std::cerr << "twin: link to the car lost at " << twin::FormatFixed(m.sim_time_s)
              << " s: " << *m.link_lost << " (brake commanded)\n";
    return kLinkLost;
  }
  if (stopped) {  // it came after the last tick: the run is whole
    std::cerr << "twin: " << *stopped << " after the run's last tick\n";
    return planner::kExitSignalBase + stop_signals.received();
  }
  return record && record->error() ? 1 : 0;
}

int Sweep(const SweepArgs& args, const std::string& solver, const twin::StopSignals& stop_signals) {
  const std::string& json_out = args.json_out;
  const std::string& media_dir = args.media_dir;
  const twin::ShardSpec shard = twin::ParseShard(args.shard);  // InputError: exit 2
  const std::optional<bridge::VescRelease> release = ParseVescFirmware(args.vesc_firmware);
  twin::OutputFiles outputs;
  if (!json_out.empty()) outputs.Add("--json", json_out);
  if (!media_dir.empty()) outputs.Reserve("--media", media_dir, true);
  const std::optional<double> margin = ParseMargin(args.margin_opt, args.margin);
  const std::filesystem::path models = twin::ModelsDir();
  AddInputs(outputs, args.files, models);
  std::vector<twin::Scenario> scenarios;
  for (const std::string& f : args.files) scenarios.push_back(Load(f, models, margin));
  twin::RequireDistinctNames(scenarios);
  // the scenarios as written, then the perturbed runs of robustness expectations
  std::vector<twin::SweepCase> all_cases = twin::EnumerateSweep(scenarios);
  for (twin::SweepCase& c : twin::EnumerateRobustness(scenarios)) all_cases.push_back(std::move(c));
  // the manifest: every case's id (twin/sweep/sweep_manifest.h)
  const std::vector<std::string> all_ids = twin::SweepIds(all_cases);
  const std::string manifest = twin::SweepManifestHash(all_ids, solver, args.vesc_firmware);
  const std::vector<twin::SweepCase> cases =
      twin::Shard(std::move(all_cases), shard.index, shard.count);
  const std::vector<std::string> ids = twin::SweepIds(cases);
  if (args.manifest) {
    twin::PrintSweepManifest(cases, ids, manifest, all_ids.size(), shard, std::cout);
    return 0;
  }
  // a sharded --json: its record beside it, what `twin sweep merge` needs
  std::optional<twin::SweepShardRecord> record;
  if (!args.shard.empty() && !json_out.empty()) {
    record =
        twin::SweepShardRecord{manifest, all_ids, shard, {}, margin, solver, args.vesc_firmware};
    for (const std::string& f : args.files) {
      record->scenarios.push_back(std::filesystem::absolute(f).lexically_normal().string());
    }
    outputs.Add("--json (shard record)", twin::SweepShardRecordPath(json_out));
  }
  std::unique_ptr<twin::SweepMedia> media;
  if (!media_dir.empty()) media = MakeSweepMedia(media_dir);
  outputs.Begin();
  // every run first: a relative expectation (time_to_goal_vs) compares with another run
  std::vector<twin::RunMetrics> runs;
  for (const twin::SweepCase& c : cases) {
    twin::Scenario sc = c.scenario;
    twin::EpisodeOptions opt;
    opt.planner = c.planner;
    opt.solver = solver;
    twin::ApplyPerturbation(c.perturbation, &sc, &opt);
    // a stop signal ends the run at its next tick; the throw then unwinds the clip (its
    // ffmpeg stopped, its temporaries removed) and the outputs: nothing is written
    opt.stop = [&stop_signals] { return stop_signals.StopReason(); };
    // media for the scenarios as written: a perturbed run would take its clip's name
    const bool record = media && !c.perturbation.Any();
    opt.vesc.release = release;
    std::unique_ptr<twin::ClipSession> clip;
    if (record) (clip = media->Begin(c))->Attach(&opt);
    runs.push_back(twin::RunEpisode(sc, models, opt));
    twin::StopSignals::ThrowIfReceived();
    if (record) media->End(c, *clip);
  }
  const twin::SweepVerdicts verdicts = twin::JudgeSweep(cases, runs, ids, std::cout);
  const int failed = verdicts.failed;
  if (!json_out.empty()) outputs.Stream("--json") << verdicts.runs.dump(2) << "\n";
  if (record) outputs.Stream("--json (shard record)") << twin::ToJson(*record).dump(1) << "\n";
  twin::StopSignals::ThrowIfReceived();  // a signal during the table: nothing committed
  outputs.Commit();
  return failed ? 1 : 0;
}

// the clip options of `run` and `replay`
void AddClipOptions(CLI::App* command, twin::ClipRequest& clip) {
  command->add_option("--clip", clip.clip, "render while simulating into an H.264 MP4");
  command->add_option("--frames", clip.frames, "render into numbered PNGs in DIR");
  command->add_option("--sheet", clip.sheet,
                      "contact sheet PNG: start, first braking, reveal, closest approach, end");
  command->add_option("--size", clip.size, "WxH, even (default 640x480)");
  command->add_option("--fps", clip.fps, "frames per simulated second, [1, 240] (default 30)");
  command->add_option("--camera", clip.camera, "chase|top|side (default chase)");
  command->add_option("--quality", clip.quality, "fast|pretty (default fast)");
  command->add_option("--overlay", clip.overlay, "all|none|hud,st,paths,speed (default all)");
  command->add_option("--gl", clip.gl, "egl|osmesa (default egl)");
}

// --localisation and --agents given empty: an error, not "not given" (the rest of the spec
// is checked when the socket is bound, twin/sense/udp_receiver.h)
const CLI::Validator kUdpSpecGiven(
    [](const std::string& text) -> std::string {
      return text.empty() ? "must be udp:HOST:PORT, got ''" : "";
    },
    "udp:HOST:PORT", "UdpSpec");

CLI::App* AddRunCommand(CLI::App& app, RunArgs& a, std::string& solver) {
  CLI::App* run = app.add_subcommand("run", "run one episode and print its summary");
  run->add_option("SCENARIO", a.file, "scenario YAML (models/FORMATS.md §3)")->required();
  a.planner_opt = run->add_option("--planner", a.planner_name, PlannerChoices());
  run->add_option("--truth", a.truths, "AGENT=FUTURE: which future the agent really follows");
  a.seed_opt = run->add_option("--seed", a.seed_value, "seed of the observation noise")
                   ->check(planner::WholeRange(0, INT64_MAX));  // as the YAML's seed: no -1
  run->add_option("--json", a.json_out, "write the run metrics (models/FORMATS.md §4) to FILE");
  run->add_option("--log", a.log_out, "write every cycle's plan as JSON lines to FILE");
  run->add_option("--solver", solver, "QP backend");
  run->add_flag("--realtime", a.realtime,
                "pace simulated time by the wall clock (always so with --bridge serial)");
  run->add_option("--bridge", a.link.bridge,
                  "memory (default) | pty (the emulator behind a pseudo-terminal) | "
                  "serial:DEVICE (a real car's VESC, paced in real time)");
  run->add_flag("--perfect-localisation", a.link.perfect_localisation,
                "feed the stack the physics' pose every tick (no noise, no latency)");
  a.margin_opt =
      run->add_option("--margin", a.margin,
                      "safety margin (m) around every agent, instead of the scenario's per agent");
  run->add_option("--vesc-latency", a.link.vesc_latency,
                  "actuation latency of the emulated VESC (s, in [0, 10]; default: the car's "
                  "calibration.actuation_latency_s)")
      ->check(planner::FiniteRange(0.0, 10.0));  // NaN and infinity too (planner/io)
  run->add_option("--vesc-firmware", a.link.vesc_firmware,
                  "firmware release of the emulated VESC, 3.60 to 7.00 (default: car.yaml's)");
  run->add_option("--localisation", a.link.external.localisation,
                  "udp:HOST:PORT: take the ego's localisation fixes from JSON lines over UDP "
                  "(README, \"Localisation and traffic from outside\")")
      ->check(kUdpSpecGiven);
  run->add_option("--agents", a.link.external.agents,
                  "udp:HOST:PORT: take agent tracks from JSON lines over UDP; agents without "
                  "one stay virtual")
      ->check(kUdpSpecGiven);
  run->add_option("--record", a.record,
                  "keep every input, frame, command and plan of the run in FILE, as it goes "
                  "(a new file; README \"Record and replay\")");
  AddClipOptions(run, a.clip);
  run->add_flag("--compare", a.compare,
                "with --clip: multi, most_likely and conservative side by side in one video");
  return run;
}

// twin replay (twin/record/replay_command.h): the options as typed, validated there
CLI::App* AddReplayCommand(CLI::App& app, twin::ReplayRequest& r) {
  CLI::App* replay = app.add_subcommand(
      "replay", "feed the stack a record's inputs and check it sends the recorded commands");
  replay->add_option("RECORD", r.record, "a record of `twin run --record`")->required();
  replay->add_option("--planner", r.planner,
                     PlannerChoices() + " instead of the record's (differences summarised)");
  AddClipOptions(replay, r.clip);
  return replay;
}

CLI::App* AddSweepCommand(CLI::App& app, SweepArgs& a, std::string& solver) {
  CLI::App* sweep =
      app.add_subcommand("sweep", "run every scenario x truth x planner, check expectations");
  sweep->add_option("SCENARIOS", a.files, "scenario YAML files")->required();
  sweep->add_option("--json", a.json_out, "write the list of run metrics to FILE");
  sweep->add_option("--shard", a.shard, "I/N: run only cases i with i mod N = I (0-based)");
  sweep->add_option("--solver", solver, "QP backend");
  sweep->add_option("--media", a.media_dir,
                    "write a clip and sheet per case, comparison sheets and videos");
  a.margin_opt = sweep->add_option("--margin", a.margin,
                                   "safety margin (m) around every agent of every scenario");
  sweep->add_flag("--manifest", a.manifest, "print the runs with their ids; run nothing");
  sweep->add_option("--vesc-firmware", a.vesc_firmware,
                    "firmware release of the emulated VESC, 3.60 to 7.00 (default: car.yaml's)");
  return sweep;
}

// twin report (twin/report/report_command.h): the options as typed, validated there
CLI::App* AddReportCommand(CLI::App& app, twin::ReportRequest& r, std::string& solver) {
  CLI::App* report = app.add_subcommand("report",
                                        "the claims report: every scenario x truth x "
                                        "planner x seed, robustness, plots");
  report->add_option("SCENARIOS", r.scenarios, "scenario YAML files")->required();
  // --seeds and --out are required; RunReport says so in one line naming them
  report->add_option("--seeds", r.seeds, "seeds per scenario x truth (1-1000)");
  report->add_option("--out", r.out, "directory for report.md, runs.json, plots/");
  report->add_option("--shard", r.shard, "I/N: only groups g with g mod N = I");
  report->add_option("--solver", solver, "QP backend");
  report->add_option("--jobs", r.jobs, "parallel processes (default: one per core)");
  report->add_option("--noise", r.noise, "observation noise factors, or none (3)");
  report->add_option("--shift", r.shift, "truth time shifts in s, or none (-0.5,0.5)");
  report->add_option("--speed", r.speed, "truth speed factors, or none (0.7,1.3)");
  report->add_option("--latency", r.latency, "VESC actuation latencies in s (0.1)");
  report->add_option("--margin", r.margin, "safety margin (m) around every agent");
  report->add_flag("--no-plots", r.no_plots, "write report.md without plots");
  report->add_flag("--manifest", r.manifest, "print the runs with their ids; run nothing");
  return report;
}

CLI::App* AddCalibrateCommand(CLI::App& app, twin::CalibrateRequest& c) {
  CLI::App* cal = app.add_subcommand(
      "calibrate", "measure the car's latency and speed loop on a stand (README, Calibrating)");
  // --bridge is required; RunCalibrateCommand says so in one line naming it
  cal->add_option("--bridge", c.bridge, "serial:DEVICE (the car on a stand) | pty (the emulator)");
  cal->add_option("--out", c.out, "write the calibration block to FILE (default: print it)");
  cal->add_flag("--yes", c.yes, "the wheels are off the ground: do not ask");
  cal->add_option("--steps", c.steps, "speed levels in m/s, held in turn (0.5,0.75)");
  cal->add_option("--repeats", c.repeats, "times through the levels, 1-50 (4)");
  cal->add_option("--hold", c.hold, "seconds each level is held, [1, 10] (1)");
  cal->add_option("--max-speed", c.max_speed, "m/s no level may exceed, at most 2 (1)");
  cal->add_option("--poll-hz", c.poll_hz, "GET_VALUES polls per second, [20, 1000] (100)");
  cal->add_option("--vesc-latency", c.vesc_latency, "emulated VESC's latency, s (car's)");
  cal->add_option("--vesc-firmware", c.vesc_firmware, "emulated VESC's release (car.yaml's)");
  return cal;
}

// twin generate (twin/scenario/generate_command.h): the options as typed, validated there
CLI::App* AddGenerateCommand(CLI::App& app, twin::GenerateRequest& g) {
  CLI::App* generate =
      app.add_subcommand("generate", "writes concrete scenarios drawn from a scenario family");
  generate->add_option("FAMILY", g.family, "scenario family YAML file")->required();
  generate->add_option("--count", g.count, "how many variants (1-10000)");
  generate->add_option("--seed", g.seed, "seed of the draws (default 0)");
  generate->add_option("--out", g.out, "a new or empty directory for the variants");
  return generate;
}

// The exit status and one line for the exception being handled (call only inside a catch).
int ReportCurrentException() {
  const planner::ExitReport report = twin::ReportCommandException();
  return Report(report.message, report.status);
}

// A usage error is one line, like every other bad input (CLI11 adds "Run with --help").
void OneLineFailures(CLI::App& app) {
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "twin: " + twin::EscapeControl(e.what()) + "\n";
  });
}

// Parses the command line; the status to exit with when that ends the command (--help: 0, a
// usage error: 2).
std::optional<int> ParseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
  return std::nullopt;
}

// `twin report merge` and `twin sweep merge` (twin/report/report_merge.h,
// twin/sweep/sweep_merge.h): their own parser, since `report` and `sweep` require scenarios
int Merge(const std::string& command, int argc, char** argv) {
  CLI::App app{"merge the shards of one manifest", "twin " + command + " merge"};
  OneLineFailures(app);
  std::string out;
  std::vector<std::string> shards;
  bool allow_missing = false;
  const bool report = command == "report";
  app.add_option(report ? "--out" : "--json", out,
                 report ? "directory for the merged report" : "the merged sweep's JSON file");
  app.add_option(report ? "SHARD_DIR" : "SHARD_JSON", shards, "the shards' outputs")->required();
  app.add_flag("--allow-missing", allow_missing, "write a partial result when runs are missing");
  if (const std::optional<int> status = ParseCommandLine(app, argc - 2, argv + 2)) return *status;
  try {
    const twin::StopSignals stop_signals;
    if (report) return twin::RunReportMerge({out, shards, allow_missing}, std::cout, std::cerr);
    return twin::RunSweepMerge({out, shards, allow_missing}, std::cout, std::cerr);
  } catch (...) {
    return ReportCurrentException();
  }
}

int Main(int argc, char** argv) {
  if (argc >= 3 && std::string(argv[2]) == "merge" &&
      (std::string(argv[1]) == "report" || std::string(argv[1]) == "sweep")) {
    return Merge(argv[1], argc, argv);
  }
  CLI::App app{
      "The MuJoCo twin of the 1/10-scale car: runs scenarios with the planner in the loop."};
  app.require_subcommand(1);
  OneLineFailures(app);
  std::string solver;
  app.add_option("--solver", solver, "QP backend (default: the first of the built-in list)");
  RunArgs run_args;
  const CLI::App* run = AddRunCommand(app, run_args, solver);
  SweepArgs sweep_args;
  AddSweepCommand(app, sweep_args, solver);
  twin::ReportRequest report_req;
  const CLI::App* report = AddReportCommand(app, report_req, solver);
  twin::GenerateRequest generate_req;
  const CLI::App* generate = AddGenerateCommand(app, generate_req);
  twin::CalibrateRequest calibrate_req;
  const CLI::App* calibrate = AddCalibrateCommand(app, calibrate_req);
  twin::ReplayRequest replay_req;
  const CLI::App* replay = AddReplayCommand(app, replay_req);
  for (int i = 0; i < argc; ++i) {
    report_req.command_line += (i ? " " : "") + std::string(i ? argv[i] : "twin");
    report_req.argv.emplace_back(i ? argv[i] : "twin");
  }

  if (const std::optional<int> status = ParseCommandLine(app, argc, argv)) return *status;
  try {
    if (!solver.empty()) {
      try {
        planner::MakeQpSolver(solver);  // fail early on an unknown backend
      } catch (const planner::InputError& e) {
        throw twin::InputError(std::string("--solver: ") + e.what());
      }
    }
    // every command: a stop signal only sets a flag, acted on by the command (README,
    // "Outputs and signals"); `run` brakes and writes its outputs, the others clean up
    const twin::StopSignals stop_signals;
    if (*run) return Run(run_args, solver, stop_signals);
    if (*replay) return twin::RunReplay(replay_req, std::cout, std::cerr);
    if (*generate) return twin::RunGenerate(generate_req, std::cout);
    if (*calibrate) {
      const twin::CalibrateOutcome c = twin::RunCalibrateCommand(
          calibrate_req, [&stop_signals] { return stop_signals.StopReason(); }, std::cout,
          std::cerr);
      return c.stopped ? planner::kExitSignalBase + stop_signals.received() : c.status;
    }
    if (*report) {
      report_req.solver = solver;
      return twin::RunReport(report_req, std::cout, std::cerr);
    }
    if (app.got_subcommand("replay")) return twin::RunReplay(replay_req, std::cout, std::cerr);
    return Sweep(sweep_args, solver, stop_signals);
  } catch (...) {
    return ReportCurrentException();
  }
}

}  // namespace

int main(int argc, char** argv) {
  // Main catches what a run throws; this is the last net, so that no exception leaves main
  try {
    return Main(argc, argv);
  } catch (...) {
    return ReportCurrentException();
  }
}
