#include "twin/report/shard_merge.h"

#include <map>

#include "twin/io/input_error.h"

namespace ddp::twin {

void RequireSameManifest(const std::filesystem::path& file, const std::string& manifest,
                         const std::filesystem::path& first_file, const std::string& first) {
  if (manifest == first) return;
  throw InputError(file.string() + ": a shard of manifest " + manifest + ", not of " + first +
                   " (" + first_file.string() +
                   "): another command, scenario file, margin or solver");
}

MergedRuns MergeById(const std::vector<std::string>& manifest,
                     const std::vector<ShardRuns>& shards) {
  std::map<std::string, std::size_t> index;  // id → its place in the manifest
  for (std::size_t i = 0; i < manifest.size(); ++i) index.emplace(manifest[i], i);
  MergedRuns merged;
  merged.from.resize(manifest.size());
  for (std::size_t s = 0; s < shards.size(); ++s) {
    for (std::size_t r = 0; r < shards[s].ids.size(); ++r) {
      const std::string& id = shards[s].ids[r];
      const auto it = index.find(id);
      if (it == index.end()) {
        throw InputError(shards[s].file.string() + ": run '" + id + "' is not in the manifest");
      }
      std::optional<MergedRuns::From>& slot = merged.from[it->second];
      if (!slot) {
        slot = MergedRuns::From{s, r};
      } else if (shards[slot->shard].result[slot->run] != shards[s].result[r]) {
        throw InputError("run " + id + ": " + shards[slot->shard].file.string() + " and " +
                         shards[s].file.string() + " hold different results");
      } else {
        ++merged.duplicates;
      }
    }
  }
  for (std::size_t i = 0; i < manifest.size(); ++i) {
    if (!merged.from[i]) merged.missing.push_back(manifest[i]);
  }
  return merged;
}

nlohmann::json WithoutWallClock(nlohmann::json metrics) {
  metrics.erase("wall_time_s");
  metrics.erase("plan_ms");
  return metrics;
}

void ReportMissing(const std::string& command, const MergedRuns& merged, bool allowed,
                   std::ostream& log) {
  const std::vector<std::string>& missing = merged.missing;
  if (missing.empty()) return;
  log << "twin " << command << " merge: " << missing.size() << " of the manifest's "
      << merged.from.size() << " runs are in no shard:";
  for (std::size_t i = 0; i < missing.size() && i < kMissingIdsListed; ++i) {
    log << " " << missing[i];
  }
  if (missing.size() > kMissingIdsListed) {
    log << " and " << missing.size() - kMissingIdsListed << " more";
  }
  log << (allowed ? "; merging the others (--allow-missing)\n"
                  : "; nothing written (--allow-missing merges the others)\n");
}

}  // namespace ddp::twin
