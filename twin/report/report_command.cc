#include "twin/report/report_command.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string_view>
#include <thread>

#include "planner/core/plain_number.h"
#include "twin/episode/stop_signals.h"
#include "twin/io/number_format.h"
#include "twin/io/model_paths.h"
#include "twin/io/output_files.h"
#include "twin/io/safe_name.h"
#include "twin/io/shard_spec.h"
#include "twin/report/claims.h"
#include "twin/report/command_exit.h"
#include "twin/report/process_pool.h"
#include "twin/report/report_case.h"
#include "twin/report/report_manifest.h"
#include "twin/report/report_markdown.h"
#include "twin/report/report_plots.h"
#include "twin/report/report_shard.h"
#include "twin/report/report_writer.h"
#include "twin/report/robustness.h"
#include "twin/scenario/scenario.h"
#include "twin/scenario/scenario_limits.h"
#include "twin/scenario/truth_text.h"
#include "twin/sweep/sweep.h"

namespace ddp::twin {

namespace fs = std::filesystem;

namespace {

constexpr int kMaxSeeds = 1000;
// --jobs: at most this many per core. More processes than cores only share them (and each
// holds a MuJoCo model and a planner); a few per core still hides a run's start-up.
constexpr int kMaxJobsPerCore = 4;
// The perturbation levels' ranges (README "The claims report"). Each perturbed scenario must
// also stay within the scenario limits (CheckLevelsFor), which depend on the scenario.
constexpr double kMaxNoiseFactor = 50.0;  // × the scenario's noise (or 0.02): 1 m from 0.02
constexpr double kMaxSpeedFactor = 5.0;   // × the truth's speed
constexpr double kMaxLatency = 1.0;       // s of VESC actuation latency

[[noreturn]] void Bad(const std::string& option, const std::string& value, const std::string& why) {
  throw ReportUsageError(option + ": '" + value + "': " + why);
}

int WholeNumber(const std::string& option, const std::string& text, int lo, int hi) {
  const std::string why =
      "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi);
  if (text.empty()) throw ReportUsageError(option + ": required; " + why);
  const std::optional<std::int64_t> v = planner::ParsePlainInteger(text);  // plain decimal
  if (!v || *v < lo || *v > hi) Bad(option, text, why);
  return static_cast<int>(*v);
}

// "a,b,c" of plain decimal numbers each in [lo, hi] (or (lo, hi] when open_lo), or "none" for
// no levels.
std::vector<double> Levels(const std::string& option, const std::string& text, double lo, double hi,
                           bool open_lo, const std::string& unit) {
  std::vector<double> levels;
  if (text == "none") return levels;
  const std::string rule =
      std::string(open_lo ? "(" : "[") + FormatGeneral(lo) + ", " + FormatGeneral(hi) + "]" + unit;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::optional<double> v = planner::ParsePlainNumber(item);
    if (!v || *v < lo || *v > hi || (open_lo && *v == lo)) {
      Bad(option, text, "expected a comma-separated list of numbers in " + rule + ", or none");
    }
    levels.push_back(*v);
  }
  // "" and "1," (getline drops a trailing empty item) are no list
  if (levels.empty() || text.back() == ',') Bad(option, text, "expected levels, or none");
  return levels;
}

// Every plot's file names (twin/report/report_plots) fit in plots/ before anything is made:
// one folder entry each (PathInside), within NAME_MAX, quotable for gnuplot.
void CheckPlotNames(const fs::path& plots, const std::vector<ReportCase>& cases) {
  // the longest name a plot writes: STEM__speed.gp.log (RunGnuplot's stderr)
  constexpr size_t kLongestSuffix = std::string_view("__speed.gp.log").size();
  constexpr size_t kMaxFileName = 255;  // NAME_MAX of the usual file systems
  for (const ReportCase& c : cases) {
    if (!c.trace) continue;
    const std::string stem = c.scenario.name + "__" + TruthSlug(TruthText(c.scenario.TruthMap()));
    try {
      (void)PathInside(plots, stem + "__speed.gp.log");
      (void)GnuplotString(stem);
    } catch (const std::invalid_argument& e) {
      throw InputError(c.scenario.source.string() + ": name: '" + c.scenario.name +
                       "' cannot name a plot: " + e.what());
    }
    if (stem.size() + kLongestSuffix > kMaxFileName) {
      throw InputError(c.scenario.source.string() + ": name: '" + c.scenario.name +
                       "' with its truth makes plot file names longer than " +
                       std::to_string(kMaxFileName) + " bytes");
    }
  }
}

// The request's options, checked: every one before any input is read or any case run.
struct ReportOptions {
  int seeds = 0;
  int jobs = 1;
  ShardSpec shard;
  std::vector<Perturbation> perturbations;
  std::optional<double> margin;
  std::string terminal;  ///< gnuplot's, unless no_plots
};

ReportOptions CheckRequest(const ReportRequest& req) {
  ReportOptions o;
  o.seeds = WholeNumber("--seeds", req.seeds, 1, kMaxSeeds);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  o.jobs = req.jobs.empty() ? cores : WholeNumber("--jobs", req.jobs, 1, kMaxJobsPerCore * cores);
  try {
    o.shard = ParseShard(req.shard);
  } catch (const std::invalid_argument& e) {
    throw ReportUsageError(e.what());
  }
  for (double v : Levels("--noise", req.noise, 0.0, kMaxNoiseFactor, false, "")) {
    o.perturbations.push_back({PerturbationKind::kNoise, v});
  }
  // within any scenario's duration here; within each scenario's own in CheckLevelsFor
  for (double v : Levels("--shift", req.shift, -scenario_limits::kMaxDuration,
                         scenario_limits::kMaxDuration, false, " s")) {
    o.perturbations.push_back({PerturbationKind::kShift, v});
  }
  for (double v : Levels("--speed", req.speed, 0.0, kMaxSpeedFactor, true, "")) {
    o.perturbations.push_back({PerturbationKind::kSpeed, v});
  }
  for (double v : Levels("--latency", req.latency, 0.0, kMaxLatency, false, " s")) {
    o.perturbations.push_back({PerturbationKind::kLatency, v});
  }
  if (!req.margin.empty()) {
    const std::optional<double> v = planner::ParsePlainNumber(req.margin);
    if (!v || *v < 0.0 || *v > scenario_limits::kMaxMargin) {
      Bad("--margin", req.margin,
          "must be a number in [0, " + FormatGeneral(scenario_limits::kMaxMargin) + "] (m)");
    }
    o.margin = v;
  }
  if (!req.manifest || !req.out.empty()) CheckReportOut(req.out);  // --manifest writes nothing
  if (!req.no_plots && !req.manifest) {
    try {
      o.terminal = FindGnuplotTerminal();
    } catch (const GnuplotUnavailable& e) {
      throw ReportUsageError(std::string("plots: ") + e.what() +
                             "; pass --no-plots to write the report without them");
    }
  }
  return o;
}

// Every case, in the cases' order whatever order they finish in; progress in tenths on `log`.
// With jobs > 1 in child processes (twin/report/process_pool), each result sent back as
// JSON; with one job here, typed.
std::vector<CaseResult> RunCases(const std::vector<ReportCase>& cases, const fs::path& models,
                                 const std::string& solver, int jobs, std::ostream& log) {
  log << "twin report: " << cases.size() << " runs on " << std::min<size_t>(jobs, cases.size())
      << " processes\n";
  size_t finished = 0;
  const size_t step = std::max<size_t>(1, cases.size() / 10);
  const auto done = [&](size_t) {
    if (++finished % step == 0 || finished == cases.size()) {
      log << "twin report: " << finished << "/" << cases.size() << " runs\n";
    }
  };
  std::vector<CaseResult> results;
  results.reserve(cases.size());
  if (jobs <= 1) {
    for (size_t i = 0; i < cases.size(); ++i) {
      StopSignals::ThrowIfReceived();  // between runs: the unwinding removes the temporaries
      results.push_back(RunReportCase(cases[i], models, solver));
      done(i);
    }
    return results;
  }
  // a child's failure comes back with the status it would have here (4 for a physics
  // blow-up, 70 for a bug), so the report's exit status does not depend on --jobs
  const std::vector<std::string> texts = RunJobs(
      cases.size(), jobs,
      [&](size_t i) { return ToJson(RunReportCase(cases[i], models, solver)).dump(); }, done,
      ReportCommandException, StopSignals::ThrowIfReceived);
  for (const std::string& t : texts) {
    results.push_back(CaseResultFromJson(nlohmann::json::parse(t)));
  }
  return results;
}

// How the report was made, for its Method section.
ReportMethod MethodOf(const ReportRequest& req, const ReportOptions& o,
                      const std::vector<Scenario>& scenarios) {
  ReportMethod method;
  method.command = req.command_line;
  for (const Scenario& s : scenarios) method.scenarios.push_back(s.name);
  method.seeds = o.seeds;
  method.shard = req.shard;  // method.runs: StreamReport's
  method.perturbations = o.perturbations;
  return method;
}

// The perturbed scenario must be one the run can use, within the scenario limits
// (scenario_limits.h) as if it had been written so: a shift within its duration, the scaled
// noise and the truth's scaled speed within their limits (--noise 1e300 put NaN probabilities
// into the planner; --shift 1e300 ended the run with exit 1).
void CheckLevelsFor(const Scenario& sc, const ReportOptions& o) {
  namespace lim = scenario_limits;
  double fastest = 0.0;
  for (const ScenarioAgent& a : sc.agents) {
    for (const AgentFuture& f : a.futures) {
      for (const planner::SpeedKnot& k : f.speed.knots()) fastest = std::max(fastest, k.v);
    }
  }
  const ObservationNoise& n = sc.observation_noise;
  const bool no_noise = n.position == 0.0 && n.heading == 0.0;  // kReferenceNoise scaled
  for (const Perturbation& p : o.perturbations) {
    const std::string level = FormatGeneral(p.level);
    const std::string of = " of scenario '" + sc.name + "'";
    if (p.kind == PerturbationKind::kShift && std::abs(p.level) > sc.duration) {
      Bad("--shift", level,
          "longer than the duration" + of + " (" + FormatGeneral(sc.duration) + " s)");
    }
    if (p.kind == PerturbationKind::kSpeed && fastest * p.level > lim::kMaxAgentSpeed) {
      Bad("--speed", level,
          "makes the agents" + of + " faster than the scenario limit of " +
              FormatGeneral(lim::kMaxAgentSpeed) + " m/s (" + FormatGeneral(fastest) + " m/s × " +
              level + ")");
    }
    if (p.kind == PerturbationKind::kNoise && !no_noise &&
        (n.position * p.level > lim::kMaxPositionNoise ||
         n.heading * p.level > lim::kMaxHeadingNoise)) {
      Bad("--noise", level,
          "makes the observation noise" + of + " exceed the scenario limits (" +
              FormatGeneral(lim::kMaxPositionNoise) + " m, " +
              FormatGeneral(lim::kMaxHeadingNoise) + " rad)");
    }
  }
}

}  // namespace

int RunReport(const ReportRequest& req, std::ostream& out, std::ostream& log) {
  const auto wall_start = std::chrono::steady_clock::now();
  const ReportOptions o = CheckRequest(req);
  const fs::path dir(req.out);
  // every input before anything is made: the scenarios, their names (one each, usable as the
  // plots' file names), no output on an input nor --out holding one
  std::optional<ReportOutFolder> made;  // before outputs: removed after their temporaries are
  OutputFiles outputs;
  if (!dir.empty()) outputs.Container("--out", dir);
  const fs::path models = ModelsDir();
  for (const std::string& f : req.scenarios) outputs.AddInput("the scenario", f);
  outputs.AddInput("the car file", models / "car.yaml");
  outputs.AddInput("the car model", models / "car.xml");
  std::vector<Scenario> scenarios;
  for (const std::string& f : req.scenarios) {
    scenarios.push_back(LoadScenario(f, models));
    if (o.margin) OverrideMargins(scenarios.back(), *o.margin);
    CheckLevelsFor(scenarios.back(), o);
    outputs.AddInput("the scene file", scenarios.back().scene_file);
  }
  RequireDistinctNames(scenarios);
  std::vector<ReportCase> all_cases = EnumerateReport(scenarios, o.seeds, o.perturbations);
  AssignReportIds(all_cases);
  const std::string manifest = ReportManifestHash(all_cases, req.solver, !req.no_plots);
  std::vector<std::string> ids;
  for (const ReportCase& c : all_cases) ids.push_back(c.id);
  const std::vector<ReportCase> cases =
      ShardReport(std::move(all_cases), o.shard.index, o.shard.count);
  if (req.manifest) {  // the runs, nothing run nor written
    PrintReportManifest(cases, manifest, ids.size(), o.shard, out);
    return 0;
  }
  if (!req.no_plots) CheckPlotNames(dir / "plots", cases);
  // report.md, runs.json and plots/ all or nothing (twin/io/output_files), their temporaries
  // made before any run; plots/ is drawn into a staging folder and replaces the old one whole;
  // a shard adds what the merge needs (shard.json)
  made.emplace(req.out);
  AddReportOutputs(outputs, dir, !req.no_plots);
  const bool sharded = !req.shard.empty();
  if (sharded) outputs.Add("--out (shard.json)", dir / kReportShardFile);
  outputs.Begin();

  const std::vector<CaseResult> results = RunCases(cases, models, req.solver, o.jobs, log);
  const WrittenReport written =
      StreamReport(outputs, MethodOf(req, o, scenarios), results, o.terminal);
  if (sharded) {
    ReportShardRecord record{manifest, std::move(ids), o.shard, req.argv, {}, o.seeds,
                             o.perturbations, !req.no_plots, results};
    if (record.argv.empty()) {  // a caller that gave the line only: its words
      std::stringstream words(req.command_line);
      for (std::string w; words >> w;) record.argv.push_back(w);
    }
    for (const Scenario& s : scenarios) record.scenarios.push_back(s.name);
    outputs.Stream("--out (shard.json)") << ToJson(record).dump() << "\n";
  }
  StopSignals::ThrowIfReceived();  // a signal while drawing: nothing committed
  outputs.Commit();
  made->Keep();

  PrintVerdicts(written.claims, out);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  out << "wrote " << (dir / "report.md").string() << ", " << (dir / "runs.json").string() << " ("
      << written.runs << " runs) and " << written.pictures << " plot(s) in " << wall
      << " s wall time, " << o.jobs << " job(s)\n";
  return 0;
}

}  // namespace ddp::twin
