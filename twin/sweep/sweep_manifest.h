#pragma once

/// @file
/// The manifest of `twin sweep` (README "Shards, the manifest and the merge"): its runs by id
/// (twin/sweep/run_id.h) in the sweep's order, the hash of the whole, `--manifest`'s listing,
/// and the record a sharded sweep writes beside its --json (FILE.shard.json) so that `twin
/// sweep merge` can check the shards against the manifest and judge the merged runs.

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "twin/io/shard_spec.h"
#include "twin/sweep/sweep.h"

namespace ddp::twin {

/// The ids of the cases (seed index 0: a sweep runs each case once, on the scenario's seed;
/// the perturbation is PerturbationText's, the level 0). One content hash per scenario.
std::vector<std::string> SweepIds(const std::vector<SweepCase>& cases);

/// The manifest hash (16 hex digits): FNV-1a 64 of the ids in order and of what changes the
/// runs without changing an id (the QP solver, the emulated VESC's firmware).
std::string SweepManifestHash(const std::vector<std::string>& ids, const std::string& solver,
                              const std::string& vesc_firmware);

/// The manifest as text, as the report's (models/FORMATS.md, "Run manifest"): the cases of
/// `shard` (Shard's), named by `ids`, each with the shard it falls in.
void PrintSweepManifest(const std::vector<SweepCase>& cases, const std::vector<std::string>& ids,
                        const std::string& hash, std::size_t manifest_runs, const ShardSpec& shard,
                        std::ostream& out);

/// FILE.shard.json of `twin sweep --shard I/N --json FILE` (models/FORMATS.md, "Sweep shard").
struct SweepShardRecord {
  std::string manifest;
  std::vector<std::string> ids;  ///< every run of the manifest, in order
  ShardSpec shard;
  std::vector<std::string> scenarios;  ///< the scenario files, absolute
  std::optional<double> margin;        ///< --margin
  std::string solver;                  ///< --solver ("" the default)
  std::string vesc_firmware;           ///< --vesc-firmware ("" car.yaml's)
};

/// The record's file beside a sweep's --json FILE.
std::string SweepShardRecordPath(const std::string& json_file);

nlohmann::json ToJson(const SweepShardRecord& record);

/// Throws std::invalid_argument naming a missing or malformed field.
SweepShardRecord SweepShardRecordFromJson(const nlohmann::json& j);

}  // namespace ddp::twin
