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
  j["run"].erase("wall_time_s");
  j["run"].erase("plan_ms");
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
  std::vector<fs::path> files;
  for (const std::string& s : req.shards) {
    files.push_back(fs::path(s) / kReportShardFile);
    outputs.AddInput("the shard", files.back());
    shards.push_back(ReadShard(files.back()));
    const ReportShardRecord& first = shards.front();
    if (shards.back().manifest != first.manifest) {
      throw InputError(files.back().string() + ": a shard of manifest " + shards.back().manifest +
                       ", not of " + first.manifest + " (" + files.front().string() +
                       "): another command, scenario file or solver");
    }
  }
  const ReportShardRecord& first = shards.front();
  std::map<std::string, size_t> index;  // id → its place in the manifest
  for (size_t i = 0; i < first.ids.size(); ++i) index.emplace(first.ids[i], i);
  std::vector<std::optional<CaseResult>> merged(first.ids.size());
  std::vector<size_t> from(first.ids.size());  // which shard delivered it
  size_t duplicates = 0;
  for (size_t s = 0; s < shards.size(); ++s) {
    for (CaseResult& r : shards[s].results) {
      const auto it = index.find(r.run.id);
      if (it == index.end()) {
        throw InputError(files[s].string() + ": run '" + r.run.id + "' is not in the manifest");
      }
      std::optional<CaseResult>& slot = merged[it->second];
      if (!slot) {
        slot = std::move(r);
        from[it->second] = s;
      } else if (Comparable(*slot) != Comparable(r)) {
        throw InputError("run " + r.run.id + ": " + files[from[it->second]].string() + " and " +
                         files[s].string() + " hold different results");
      } else {
        ++duplicates;
      }
    }
  }
  std::vector<std::string> missing;
  std::vector<CaseResult> results;
  for (size_t i = 0; i < merged.size(); ++i) {
    if (merged[i]) {
      results.push_back(std::move(*merged[i]));
    } else {
      missing.push_back(first.ids[i]);
    }
  }
  if (!missing.empty()) {
    log << "twin report merge: " << missing.size() << " of the manifest's " << merged.size()
        << " runs are in no shard:";
    for (size_t i = 0; i < missing.size() && i < kMissingIdsListed; ++i) log << " " << missing[i];
    if (missing.size() > kMissingIdsListed) {
      log << " and " << missing.size() - kMissingIdsListed << " more";
    }
    log << (req.allow_missing ? "; writing a partial report (--allow-missing)\n"
                              : "; nothing written (--allow-missing writes a partial report)\n");
    if (!req.allow_missing) return 1;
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
  method.missing = missing.size();
  made.emplace(req.out);
  AddReportOutputs(outputs, dir, first.plots);
  outputs.Begin();
  const WrittenReport written = StreamReport(outputs, method, results, terminal);
  StopSignals::ThrowIfReceived();  // a signal while drawing: nothing committed
  outputs.Commit();
  made->Keep();
  PrintVerdicts(written.claims, out);
  out << "merged " << shards.size() << " shard(s) (" << duplicates << " duplicate run(s) dropped)"
      << " into " << (dir / "report.md").string() << ", " << (dir / "runs.json").string() << " ("
      << written.runs << " runs" << (missing.empty() ? "" : ", partial") << ") and "
      << written.pictures << " plot(s)\n";
  return 0;
}

}  // namespace ddp::twin
