#pragma once

/// @file
/// `twin sweep merge --json FILE SHARD.json... [--allow-missing]` (README "Shards, the
/// manifest and the merge"): reads each shard's --json and its record (SHARD.json.shard.json,
/// twin/sweep/sweep_manifest.h), rejects shards of another manifest, loads the scenarios the
/// record names and checks they still make that manifest, takes every run once by its id
/// (twin/report/shard_merge.h), then judges the merged runs as `twin sweep` judges its own —
/// relative expectations too, now that every run is there — and writes FILE.

#include <ostream>
#include <string>
#include <vector>

namespace ddp::twin {

/// The merge's options as typed.
struct SweepMergeRequest {
  std::string json;                 ///< --json FILE
  std::vector<std::string> shards;  ///< the shards' --json files
  bool allow_missing = false;
};

/// Merges; prints the sweep's table. Returns 0 when every expectation held, 1 when one failed
/// or runs are missing (not allowed: their ids on `log`, nothing written; allowed: the others
/// merged and judged). Throws InputError naming the file for a shard that cannot be read, of
/// another manifest, or disagreeing with another on a run; for scenarios that changed.
int RunSweepMerge(const SweepMergeRequest& request, std::ostream& out, std::ostream& log);

}  // namespace ddp::twin
