#pragma once

/// @file
/// The manifest of `twin report`: every run it makes, named by its id (twin/sweep/run_id.h),
/// in EnumerateReport's order, and the hash that tells one manifest from another — what a
/// shard records so that `twin report merge` can reject shards of other manifests and name the
/// runs no shard delivered. `twin report ... --manifest` prints it without running anything.

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "twin/io/shard_spec.h"
#include "twin/report/report_case.h"

namespace ddp::twin {

/// Sets every case's id from its scenario's content hash (read once per scenario), truth,
/// planner, seed index and perturbation. The seed is not among the fields: it is the
/// scenario's seed + the seed index, itself a function of the id's fields, and the three
/// planners of one group share it on purpose (the claims compare them on the same noise).
void AssignReportIds(std::vector<ReportCase>& cases);

/// The manifest hash (16 hex digits): FNV-1a 64 of every id in order and of what changes the
/// runs or the report without changing an id (the QP solver, whether plots are drawn).
std::string ReportManifestHash(const std::vector<ReportCase>& cases, const std::string& solver,
                               bool plots);

/// The manifest as text (models/FORMATS.md, "Run manifest"): a "# manifest HASH: R runs,
/// shards of N" line, a header, then one tab-separated line per case of `cases` (id, scenario,
/// truth, planner, seed index, perturbation, level, shard — its group mod N).
void PrintReportManifest(const std::vector<ReportCase>& cases, const std::string& hash,
                         std::size_t manifest_runs, const ShardSpec& shard, std::ostream& out);

}  // namespace ddp::twin
