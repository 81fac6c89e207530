#pragma once

/// @file
/// Run ids (README "Shards, the manifest and the merge"): every run of `twin sweep` and `twin
/// report` is named by 16 hex digits of FNV-1a 64 (twin/io/fnv_hash) over what makes the run —
/// the scenario's content, its truth, the planner, the seed index and the perturbation with
/// its level — never over the shard or the host, so a run keeps its id however the work is
/// split, and shards of one manifest can be merged and checked against it.

#include <optional>
#include <string>

#include "twin/scenario/scenario.h"

namespace ddp::twin {

/// The scenario's content hash (16 hex digits): FNV-1a 64 of its YAML file's bytes, a NUL,
/// its scene file's bytes, then every agent's margin as run (so `--margin` makes other runs).
/// The bytes rather than a canonical form of the parsed scenario: there is no canonical
/// writer to keep in step with the parser, and any edit of the file — a comment too — gives
/// new ids, the safe side when shards made from two versions of a file meet in one merge.
/// Throws InputError when a file cannot be read (a scenario parsed from text has none).
std::string ScenarioContentHash(const Scenario& scenario);

/// What names a run.
struct RunIdFields {
  std::string scenario_hash;  ///< ScenarioContentHash
  std::string truth;          ///< TruthText of the truth map
  std::string planner;
  int seed_index = 0;
  std::string perturbation = "none";  ///< report: the kind; sweep: PerturbationText
  double level = 0.0;                 ///< report: the kind's level; sweep: 0
};

/// The id: HexId(Fnv1a64 of the fields, one "name=value" line each, numbers in %.17g).
std::string RunId(const RunIdFields& fields);

/// A sweep run's perturbation in full precision ("none", or "latency=0.1;speed=1.3;...").
std::string PerturbationText(const RunPerturbation& perturbation);

}  // namespace ddp::twin
