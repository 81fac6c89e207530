#pragma once

/// @file
/// `twin report merge --out DIR SHARD_DIR... [--allow-missing]` (README "Shards, the manifest
/// and the merge"): reads each shard's shard.json (twin/report/report_shard.h), rejects shards
/// of another manifest than the first's, drops runs delivered twice with identical results
/// (wall clock aside), and writes the report.md, runs.json and plots/ a single-machine run of
/// the same command writes (the same writer, twin/report/report_writer), all or nothing.

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace ddp::twin {

/// The merge's options as typed.
struct ReportMergeRequest {
  std::string out;
  std::vector<std::string> shards;  ///< the shards' --out directories
  bool allow_missing = false;
};

/// Merges. Returns 0 once the report is written (marked partial when runs were missing and
/// allowed), 1 when runs of the manifest are missing and not allowed — their ids (the first
/// kMissingIdsListed and how many more) on `log`, nothing written. Throws ReportUsageError
/// for bad options, InputError naming the file for a shard that cannot be read, is of another
/// manifest, holds a run outside it, or disagrees with another shard on a run's result (exit 2).
int RunReportMerge(const ReportMergeRequest& request, std::ostream& out, std::ostream& log);

/// The shard's command line as the unsharded command: `--shard I/N` dropped, --out's value
/// made `out`; words joined by spaces (as twin_main joins the command line).
std::string UnshardedCommand(const std::vector<std::string>& argv, const std::string& out);

}  // namespace ddp::twin
