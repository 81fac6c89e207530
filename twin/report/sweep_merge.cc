#include "twin/report/sweep_merge.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>

#include "twin/episode/stop_signals.h"
#include "twin/io/input_error.h"
#include "twin/io/model_paths.h"
#include "twin/io/output_files.h"
#include "twin/io/yaml_fields.h"
#include "twin/report/report_run.h"
#include "twin/report/shard_merge.h"
#include "twin/sweep/sweep.h"
#include "twin/sweep/sweep_manifest.h"
#include "twin/sweep/sweep_table.h"

namespace ddp::twin {

namespace fs = std::filesystem;

namespace {

// a sweep's --json and its record: bounded, far above any sweep's
constexpr std::uintmax_t kMaxShardBytes = 1ULL << 32U;

nlohmann::json ReadJson(const fs::path& file, const std::string& what) {
  const std::string text = ReadTextFile(file, kMaxShardBytes);  // InputError naming it
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string() + ": not " + what + ": " + e.what());
  }
}

}  // namespace

int RunSweepMerge(const SweepMergeRequest& req, std::ostream& out, std::ostream& log) {
  if (req.json.empty()) throw InputError("--json: required; the merged sweep's file");
  if (req.shards.empty()) throw InputError("SHARD_JSON: required; the shards' --json files");
  OutputFiles outputs;
  outputs.Add("--json", req.json);

  std::vector<SweepShardRecord> records;
  std::vector<nlohmann::json> arrays;  // each shard's runs as written
  std::vector<ShardRuns> runs;
  for (const std::string& s : req.shards) {
    const fs::path record_file = SweepShardRecordPath(s);
    outputs.AddInput("the shard", s);
    outputs.AddInput("the shard record", record_file);
    const nlohmann::json record = ReadJson(record_file, "a sweep shard record");
    try {
      records.push_back(SweepShardRecordFromJson(record));
    } catch (const std::invalid_argument& e) {
      throw InputError(record_file.string() + ": not a sweep shard record: " + e.what());
    }
    RequireSameManifest(record_file, records.back().manifest,
                        SweepShardRecordPath(req.shards.front()), records.front().manifest);
    arrays.push_back(ReadJson(s, "a sweep's --json"));
    ShardRuns shard{s, {}, {}};
    if (!arrays.back().is_array()) throw InputError(s + ": not a sweep's --json: not a list");
    for (const nlohmann::json& run : arrays.back()) {
      if (!run.is_object() || !run.contains("id") || !run.at("id").is_string()) {
        throw InputError(s + ": a run without an id (not made by a sharded sweep)");
      }
      shard.ids.push_back(run.at("id").get<std::string>());
      nlohmann::json metrics = WithoutWallClock(run);
      // the verdicts depended on the shard (unchecked relative ones); they are judged again
      metrics.erase("expectations_failed");
      metrics.erase("expectations_unchecked");
      shard.result.push_back(std::move(metrics));
    }
    runs.push_back(std::move(shard));
  }
  const SweepShardRecord& first = records.front();

  // the scenarios as the shards ran them: the same manifest, or the files changed since
  const fs::path models = ModelsDir();
  std::vector<Scenario> scenarios;
  for (const std::string& f : first.scenarios) {
    outputs.AddInput("the scenario", f);
    scenarios.push_back(LoadScenario(f, models));
    if (first.margin) OverrideMargins(scenarios.back(), *first.margin);
  }
  RequireDistinctNames(scenarios);
  std::vector<SweepCase> cases = EnumerateSweep(scenarios);
  for (SweepCase& c : EnumerateRobustness(scenarios)) cases.push_back(std::move(c));
  const std::vector<std::string> ids = SweepIds(cases);
  const std::string now = SweepManifestHash(ids, first.solver, first.vesc_firmware);
  if (now != first.manifest || ids != first.ids) {
    throw InputError(SweepShardRecordPath(req.shards.front()) +
                     ": its scenarios now make manifest " + now + ", not the shards' " +
                     first.manifest + " (a file changed since)");
  }

  const MergedRuns merged = MergeById(ids, runs);
  ReportMissing("sweep", merged, req.allow_missing, log);
  if (!merged.missing.empty() && !req.allow_missing) return 1;
  std::vector<SweepCase> present;
  std::vector<RunMetrics> metrics;
  std::vector<std::string> present_ids;
  for (size_t i = 0; i < merged.from.size(); ++i) {
    if (!merged.from[i]) continue;
    const nlohmann::json& run = arrays[merged.from[i]->shard][merged.from[i]->run];
    try {
      metrics.push_back(RunMetricsFromJson(run));
    } catch (const std::exception& e) {
      throw InputError(req.shards[merged.from[i]->shard] + ": run " + ids[i] + ": " + e.what());
    }
    present.push_back(cases[i]);
    present_ids.push_back(ids[i]);
  }
  outputs.Begin();
  const SweepVerdicts v = JudgeSweep(present, metrics, present_ids, out);
  outputs.Stream("--json") << v.runs.dump(2) << "\n";
  StopSignals::ThrowIfReceived();  // a signal during the table: nothing committed
  outputs.Commit();
  out << "merged " << req.shards.size() << " shard(s) (" << merged.duplicates
      << " duplicate run(s) dropped" << (merged.missing.empty() ? "" : ", partial") << ") into "
      << req.json << "\n";
  return v.failed > 0 || !merged.missing.empty() ? 1 : 0;
}

}  // namespace ddp::twin
