// twin — runs scenarios of the MuJoCo twin with the planner in the loop.
//   twin run SCENARIO.yaml [--planner P] [--truth AGENT=FUTURE]... [--seed N] [--json FILE]
//            [--log FILE] [--solver NAME] [--realtime] [--margin M]
//            [--bridge memory|pty|serial:DEVICE] [--perfect-localisation] [--vesc-latency S]
//            [--vesc-firmware X.YY] [--localisation udp:HOST:PORT] [--agents udp:HOST:PORT]
//            [--clip FILE.mp4] [--frames DIR] [--sheet FILE.png] [--size WxH] [--fps F]
//            [--camera chase|top|side] [--quality fast|pretty] [--overlay LIST] [--gl egl|osmesa]
//   twin sweep SCENARIO.yaml... [--json FILE] [--shard I/N] [--solver NAME] [--media DIR]
//              [--margin M] [--vesc-firmware X.YY]
//   twin report SCENARIO.yaml... --seeds N --out DIR [--shard I/N] [--solver NAME] [--jobs J]
//               [--noise L,..] [--shift S,..] [--speed K,..] [--latency S,..] [--margin M]
//               [--no-plots]
// Exit status: 0 done (sweep: every expectation held); 1 a sweep expectation failed or another
// failure during the run; 2 bad input or usage (one line naming the file and field, the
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
#include "twin/car/car_config.h"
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
#include "twin/render/gl_context.h"
#include "twin/render/mp4_encoder.h"
#include "twin/report/command_exit.h"
#include "twin/report/report_command.h"
#include "twin/scenario/scenario.h"
#include "twin/scenario/scenario_limits.h"
#include "twin/scenario/truth_text.h"
#include "twin/sense/external_feed.h"
#include "twin/sweep/sweep.h"
#include "twin/sweep/sweep_media.h"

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
  std::string file, planner_name = "multi", json_out, log_out, margin;
  std::vector<std::string> truths;
  std::uint64_t seed_value = 0;
  const CLI::Option* seed_opt = nullptr;  // given?
  const CLI::Option* margin_opt = nullptr;
  bool realtime = false;
  LinkChoice link;
  twin::ClipRequest clip;
};

// `twin sweep`'s arguments as typed; validated by Sweep.
struct SweepArgs {
  std::vector<std::string> files;
  std::string json_out, shard, media_dir, margin, vesc_firmware;
  const CLI::Option* margin_opt = nullptr;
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
    twin::render::ProbeGl(base.gl);
  } catch (const std::runtime_error& e) {  // FfmpegUnavailable, GlUnavailable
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
  // every output path before the run: all of them written, or none (the clip and the sheet
  // too; --frames is a directory, filled frame by frame: checked only)
  twin::OutputFiles outputs;
  if (!json_out.empty()) outputs.Add("--json", json_out);
  if (!log_out.empty()) outputs.Add("--log", log_out);
  if (!clip_request.clip.empty()) outputs.AddWrittenElsewhere("--clip", clip_request.clip);
  if (!clip_request.sheet.empty()) outputs.AddWrittenElsewhere("--sheet", clip_request.sheet);
  if (!clip_request.frames.empty()) outputs.Reserve("--frames", clip_request.frames, true);
  const std::filesystem::path models = twin::ModelsDir();
  AddInputs(outputs, {file}, models);
  twin::Scenario sc = Load(file, models, margin);
  outputs.AddInput("the scene file", sc.scene_file);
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
  // a clip: ffmpeg and GL checked before the run; the recording only reads it
  std::unique_ptr<twin::ClipSession> clip;
  if (clip_request.Any()) {
    PreflightClip(clip_options);
    clip = std::make_unique<twin::ClipSession>(
        clip_options, twin::OverlayIdentity{sc.name, planner_name, twin::TruthText(sc.TruthMap())});
    clip->Attach(&opt);
  }
  // a stop signal brakes the car and ends the run as a lost link does, outputs written
  // and stale outside inputs brake it the same way (exit 6)
  opt.stop = [&stop_signals, &feed]() -> std::optional<std::string> {
    if (std::optional<std::string> why = stop_signals.StopReason()) return why;
    if (feed) return feed->stale();
    return std::nullopt;
  };
  twin::RunMetrics m = twin::RunEpisode(sc, models, opt);
  if (feed) m.external_inputs = feed->Report();
  if (feed && feed->localisation_endpoint()) {  // the twin's own localisation was replaced
    m.estimate = "odometry + localisation from " + feed->localisation_endpoint()->ToString();
  }
  PrintSummary(m);
  for (const auto& [fault, replies] : m.vesc_faults) {
    std::cerr << "twin: the VESC reported " << fault << " in " << replies << " replies\n";
  }
  if (clip) PrintClip(clip->Finish(), clip_options);
  if (!json_out.empty()) outputs.Stream("--json") << twin::ToJson(m).dump(2) << "\n";
  outputs.Commit();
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
  return 0;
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
  const std::vector<twin::SweepCase> cases =
      twin::Shard(std::move(all_cases), shard.index, shard.count);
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
  nlohmann::json all = nlohmann::json::array();
  int failed = 0, unchecked = 0;
  // a run's truth, and the perturbation it was made under
  const auto truth_text = [](const twin::SweepCase& c) {
    return twin::TruthText(c.scenario.TruthMap()) +
           (c.perturbation.Any() ? " @ " + c.perturbation.Describe() : "");
  };
  // the truth column is as wide as the widest truth of this sweep
  size_t truth_w = 6;
  for (const twin::SweepCase& c : cases) truth_w = std::max(truth_w, truth_text(c).size() + 2);
  const int tw = static_cast<int>(truth_w);
  std::cout << std::left << std::setw(24) << "scenario" << std::setw(14) << "planner"
            << std::setw(tw) << "truth" << std::setw(9) << "collided" << std::setw(9) << "at_fault"
            << std::setw(8) << "goal" << std::setw(10) << "clear_m" << std::setw(8) << "ttc_s"
            << std::setw(9) << "t_goal" << std::setw(8) << "v_min" << std::setw(8) << "brake"
            << "result\n";
  for (size_t i = 0; i < cases.size(); ++i) {
    const twin::RunMetrics& m = runs[i];
    const twin::RunPerturbation& p = cases[i].perturbation;
    // a relative expectation compares with runs made under the same perturbation
    std::vector<twin::RunMetrics> peers;
    for (size_t k = 0; k < cases.size(); ++k) {
      if (cases[k].perturbation == p) peers.push_back(runs[k]);
    }
    const twin::ExpectationReport check = twin::CheckExpectations(cases[i].scenario, m, peers, p);
    const std::vector<std::string>& why = check.failed;
    failed += !why.empty();
    unchecked += !check.unchecked.empty();
    nlohmann::json j = twin::ToJson(m);
    if (p.Any()) j["perturbation"] = p.Describe();
    j["expectations_failed"] = why;
    j["expectations_unchecked"] = check.unchecked;
    all.push_back(j);
    std::cout << std::left << std::setw(24) << m.scenario << std::setw(14) << m.planner
              << std::setw(tw) << truth_text(cases[i]) << std::setw(9)
              << (m.collided ? "YES" : "no") << std::setw(9) << (m.at_fault_collided ? "YES" : "no")
              << std::setw(8) << (m.reached_goal ? "yes" : "no") << std::setw(10)
              << twin::FormatFixed(m.min_clearance_m) << std::setw(8)
              << (m.min_time_to_collision_s ? twin::FormatFixed(*m.min_time_to_collision_s)
                                            : std::string("-"))
              << std::setw(9)
              << (m.time_to_goal_s ? twin::FormatFixed(*m.time_to_goal_s) : std::string("-"))
              << std::setw(8) << twin::FormatFixed(m.min_speed_mps) << std::setw(8)
              << twin::FormatFixed(m.max_brake_decel_mps2)
              << (why.empty() ? "ok" : "FAIL: " + why.front()) << "\n";
    for (size_t k = 1; k < why.size(); ++k)
      std::cout << std::setw(tw + 107) << "" << why[k] << "\n";
  }
  std::cout << cases.size() - failed << " passed, " << failed << " failed";
  if (unchecked > 0) {
    std::cout << " (" << unchecked << " with relative expectations unchecked: their other run "
              << "is in another shard)";
  }
  std::cout << "\n";
  if (!json_out.empty()) outputs.Stream("--json") << all.dump(2) << "\n";
  twin::StopSignals::ThrowIfReceived();  // a signal during the table: nothing committed
  outputs.Commit();
  return failed ? 1 : 0;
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
  run->add_option("--planner", a.planner_name, PlannerChoices());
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
  twin::ClipRequest& clip = a.clip;
  run->add_option("--clip", clip.clip, "render while simulating into an H.264 MP4");
  run->add_option("--frames", clip.frames, "render into numbered PNGs in DIR");
  run->add_option("--sheet", clip.sheet, "contact sheet PNG: start, reveal, closest approach, end");
  run->add_option("--size", clip.size, "WxH, even (default 640x480)");
  run->add_option("--fps", clip.fps, "frames per simulated second, [1, 240] (default 30)");
  run->add_option("--camera", clip.camera, "chase|top|side (default chase)");
  run->add_option("--quality", clip.quality, "fast|pretty (default fast)");
  run->add_option("--overlay", clip.overlay, "all|none|hud,st,paths,speed (default all)");
  run->add_option("--gl", clip.gl, "egl|osmesa (default egl)");
  return run;
}

CLI::App* AddSweepCommand(CLI::App& app, SweepArgs& a, std::string& solver) {
  CLI::App* sweep =
      app.add_subcommand("sweep", "run every scenario x truth x planner, check expectations");
  sweep->add_option("SCENARIOS", a.files, "scenario YAML files")->required();
  sweep->add_option("--json", a.json_out, "write the list of run metrics to FILE");
  sweep->add_option("--shard", a.shard, "I/N: run only cases i with i mod N = I (0-based)");
  sweep->add_option("--solver", solver, "QP backend");
  sweep->add_option("--media", a.media_dir, "write a clip and sheet per case, comparison sheets");
  a.margin_opt = sweep->add_option("--margin", a.margin,
                                   "safety margin (m) around every agent of every scenario");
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
  return report;
}

// The exit status and one line for the exception being handled (call only inside a catch).
int ReportCurrentException() {
  const planner::ExitReport report = twin::ReportCommandException();
  return Report(report.message, report.status);
}

int Main(int argc, char** argv) {
  CLI::App app{
      "The MuJoCo twin of the 1/10-scale car: runs scenarios with the planner in the loop."};
  app.require_subcommand(1);
  // a usage error is one line, like every other bad input (CLI11 adds "Run with --help")
  app.failure_message([](const CLI::App*, const CLI::Error& e) {
    return "twin: " + twin::EscapeControl(e.what()) + "\n";
  });
  std::string solver;
  app.add_option("--solver", solver, "QP backend (default: the first of the built-in list)");
  RunArgs run_args;
  const CLI::App* run = AddRunCommand(app, run_args, solver);
  SweepArgs sweep_args;
  AddSweepCommand(app, sweep_args, solver);
  twin::ReportRequest report_req;
  const CLI::App* report = AddReportCommand(app, report_req, solver);
  for (int i = 0; i < argc; ++i) {
    report_req.command_line += (i ? " " : "") + std::string(i ? argv[i] : "twin");
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitBadInput;
  }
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
    if (*report) {
      report_req.solver = solver;
      return twin::RunReport(report_req, std::cout, std::cerr);
    }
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
