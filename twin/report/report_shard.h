#pragma once

/// @file
/// DIR/shard.json of `twin report --shard I/N` (models/FORMATS.md, "Report shard"): what
/// `twin report merge` needs to write the report a single-machine run writes — the manifest
/// the shard belongs to (its hash and every id in order), I and N, the command line, what the
/// report's Method section says, and every run's full result (metrics, the speed trace and the
/// ST snapshot of the plotted runs). Written with runs.json and report.md, all or nothing.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "twin/io/shard_spec.h"
#include "twin/report/perturbation.h"
#include "twin/report/report_case.h"

namespace ddp::twin {

/// The file a shard's --out holds beside runs.json and report.md.
inline constexpr const char* kReportShardFile = "shard.json";

struct ReportShardRecord {
  std::string manifest;          ///< ReportManifestHash
  std::vector<std::string> ids;  ///< every run of the manifest, in its order
  ShardSpec shard;
  std::vector<std::string> argv;       ///< the shard's command line, word by word
  std::vector<std::string> scenarios;  ///< the scenarios' names, as given
  int seeds = 0;
  std::vector<Perturbation> perturbations;
  bool plots = true;
  std::vector<CaseResult> results;  ///< this shard's runs, in the manifest's order
};

nlohmann::json ToJson(const ReportShardRecord& record);

/// Reads a record back; throws std::invalid_argument naming a missing or malformed field
/// (nlohmann's type errors are turned into it too).
ReportShardRecord ReportShardRecordFromJson(const nlohmann::json& j);

}  // namespace ddp::twin
