#pragma once

/// @file
/// What `twin report merge` and `twin sweep merge` share: shards of one manifest only, each
/// run of the manifest taken once by its id — a run delivered twice must have the same result
/// (wall clock aside) and is dropped —, no run outside the manifest, and the missing runs
/// named. (In twin/report/ rather than twin/sweep/: the sweep's merge reads runs back with
/// report_run's RunMetricsFromJson.)

#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace ddp::twin {

/// How many missing ids a merge names (then a count of the rest).
inline constexpr std::size_t kMissingIdsListed = 10;

/// Throws InputError naming `file` when its manifest is not the first shard's.
void RequireSameManifest(const std::filesystem::path& file, const std::string& manifest,
                         const std::filesystem::path& first_file, const std::string& first);

/// One shard's runs as the merge compares them.
struct ShardRuns {
  std::filesystem::path file;          ///< for messages
  std::vector<std::string> ids;        ///< each run's id
  std::vector<nlohmann::json> result;  ///< each run's result, wall-clock fields out
};

/// Where each run of a manifest came from.
struct MergedRuns {
  struct From {
    std::size_t shard = 0;
    std::size_t run = 0;
  };
  std::vector<std::optional<From>> from;  ///< per manifest id, in its order
  std::vector<std::string> missing;       ///< the ids no shard delivered, in order
  std::size_t duplicates = 0;             ///< runs dropped as delivered before
};

/// Takes each run of `manifest` from the first shard that has it. Throws InputError naming the
/// file for a run outside the manifest, and naming the run and both files for two shards that
/// disagree on its result.
MergedRuns MergeById(const std::vector<std::string>& manifest,
                     const std::vector<ShardRuns>& shards);

/// Run metrics as a merge compares them: wall_time_s and plan_ms (the wall clock) out.
nlohmann::json WithoutWallClock(nlohmann::json metrics);

/// Names the missing runs on `log` (the first kMissingIdsListed and how many more), saying
/// whether `command` goes on (`allowed`) or writes nothing. Nothing when none is missing.
void ReportMissing(const std::string& command, const MergedRuns& merged, bool allowed,
                   std::ostream& log);

}  // namespace ddp::twin
