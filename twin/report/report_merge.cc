#include "twin/report/report_merge.h"

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "twin/episode/stop_signals.h"
#include "twin/io/input_error.h"
#include "twin/io/output_files.h"
#include "twin/io/yaml_fields.h"
#include "twin/report/report_command.h"
#include "twin/report/report_plots.h"
#include "twin/report/report_shard.h"
#include "twin/report/report_writer.h"
#include "twin/report/shard_merge.h"

namespace ddp::twin {

namespace fs = std::filesystem;

namespace {

// a shard.json holds every run's trace: far more than a scenario, bounded all the same
constexpr std::uintmax_t kMaxShardBytes = 1ULL << 32U;

ReportShardRecord ReadShard(const fs::path& file) {
  const std::string text = ReadTextFile(file, kMaxShardBytes);  // InputError naming it
  try {
    return ReportShardRecordFromJson(nlohmann::json::parse(text));
  } catch (const std::exception& e) {  // a parse error or a bad field
    throw InputError(file.string() + ": not a report shard: " + e.what());
  }
}

// a result as the merge compares it: the wall-clock fields (the only ones a rerun changes) out
nlohmann::json Comparable(const CaseResult& r) {
  nlohmann::json j = ToJson(r);
  j["run"] = WithoutWallClock(j["run"]);
  return j;
}

}  // namespace

std::string UnshardedCommand(const std::vector<std::string>& argv, const std::string& out) {
  std::string command;
  const auto add = [&command](const std::string& w) {
    command += (command.empty() ? "" : " ") + w;
  };
  for (size_t i = 0; i < argv.size(); ++i) {
    const std::string& w = argv[i];
    if (w == "--shard" && i + 1 < argv.size()) {
      ++i;
    } else if (w.rfind("--shard=", 0) == 0) {
      continue;
    } else if (w == "--out" && i + 1 < argv.size()) {
      add(w);
      add(out);
      ++i;
    } else if (w.rfind("--out=", 0) == 0) {
      add("--out=" + out);
    } else {
      add(w);
    }
  }
  return command;
}

int RunReportMerge(const ReportMergeRequest& req, std::ostream& out, std::ostream& log) {
  CheckReportOut(req.out);
  if (req.shards.empty()) throw ReportUsageError("SHARD_DIR: required; the shards' --out folders");
  std::optional<ReportOutFolder> made;  // before outputs: removed after their temporaries are
  OutputFiles outputs;
  const fs::path dir(req.out);
  outputs.Container("--out", dir);  // no shard inside the merged report's folder

  std::vector<ReportShardRecord> shards;
  std::vector<ShardRuns> runs;
  for (const std::string& s : req.shards) {
    const fs::path file = fs::path(s) / kReportShardFile;
    outputs.AddInput("the shard", file);
    shards.push_back(ReadShard(file));
    RequireSameManifest(file, shards.back().manifest, runs.empty() ? file : runs.front().file,
                        shards.front().manifest);
    ShardRuns shard{file, {}, {}};
    for (const CaseResult& r : shards.back().results) {
      shard.ids.push_back(r.run.id);
      shard.result.push_back(Comparable(r));
    }
    runs.push_back(std::move(shard));
  }
  const ReportShardRecord& first = shards.front();
  const MergedRuns merged = MergeById(first.ids, runs);
  ReportMissing("report", merged, req.allow_missing, log);
  if (!merged.missing.empty() && !req.allow_missing) return 1;
  std::vector<CaseResult> results;
  for (const std::optional<MergedRuns::From>& f : merged.from) {
    if (f) results.push_back(shards[f->shard].results[f->run]);
  }

  std::string terminal;
  if (first.plots) {
    try {
      terminal = FindGnuplotTerminal();
    } catch (const GnuplotUnavailable& e) {
      throw ReportUsageError(std::string("plots: ") + e.what() +
                             " (the shards drew plots, so the merge does)");
    }
  }
  ReportMethod method;
  method.command = UnshardedCommand(first.argv, req.out);
  method.scenarios = first.scenarios;
  method.seeds = first.seeds;
  method.perturbations = first.perturbations;
  method.missing = merged.missing.size();
  made.emplace(req.out);
  AddReportOutputs(outputs, dir, first.plots);
  outputs.Begin();
  const WrittenReport written = StreamReport(outputs, method, results, terminal);
  StopSignals::ThrowIfReceived();  // a signal while drawing: nothing committed
  outputs.Commit();
  made->Keep();
  PrintVerdicts(written.claims, out);
  out << "merged " << shards.size() << " shard(s) (" << merged.duplicates
      << " duplicate run(s) dropped)"
      << " into " << (dir / "report.md").string() << ", " << (dir / "runs.json").string() << " ("
      << written.runs << " runs" << (merged.missing.empty() ? "" : ", partial") << ") and "
      << written.pictures << " plot(s)\n";
  return 0;
}

}  // namespace ddp::twin
