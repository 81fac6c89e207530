#include "twin/sweep/sweep_manifest.h"

#include <map>
#include <stdexcept>

#include "twin/io/fnv_hash.h"
#include "twin/io/json_field.h"
#include "twin/scenario/truth_text.h"
#include "twin/sweep/run_id.h"

namespace ddp::twin {

namespace {

constexpr const char* kFormat = "ddplan sweep shard 1";

}  // namespace

std::vector<std::string> SweepIds(const std::vector<SweepCase>& cases) {
  std::map<std::string, std::string> hashes;  // scenario name (distinct) → content hash
  std::vector<std::string> ids;
  for (const SweepCase& c : cases) {
    auto it = hashes.find(c.scenario.name);
    if (it == hashes.end()) {
      it = hashes.emplace(c.scenario.name, ScenarioContentHash(c.scenario)).first;
    }
    ids.push_back(RunId({it->second, TruthText(c.scenario.TruthMap()), planner::ToString(c.planner),
                         0, PerturbationText(c.perturbation), 0.0}));
  }
  return ids;
}

std::string SweepManifestHash(const std::vector<std::string>& ids, const std::string& solver,
                              const std::string& vesc_firmware) {
  std::uint64_t h = Fnv1a64("ddplan sweep manifest 1\nsolver=" + solver +
                            "\nvesc_firmware=" + vesc_firmware + "\n");
  for (const std::string& id : ids) h = Fnv1a64(id + "\n", h);
  return HexId(h);
}

void PrintSweepManifest(const std::vector<SweepCase>& cases, const std::vector<std::string>& ids,
                        const std::string& hash, std::size_t manifest_runs, const ShardSpec& shard,
                        std::ostream& out) {
  out << "# manifest " << hash << ": " << manifest_runs << " runs, shards of " << shard.count
      << "; listed: " << cases.size() << "\n"
      << "id\tscenario\ttruth\tplanner\tseed_index\tperturbation\tlevel\tshard\n";
  for (size_t i = 0; i < cases.size(); ++i) {
    const SweepCase& c = cases[i];
    out << ids[i] << "\t" << c.scenario.name << "\t" << TruthText(c.scenario.TruthMap()) << "\t"
        << planner::ToString(c.planner) << "\t0\t"
        << (c.perturbation.Any() ? c.perturbation.Describe() : "none") << "\t-\t" << shard.index
        << "\n";
  }
}

std::string SweepShardRecordPath(const std::string& json_file) { return json_file + ".shard.json"; }

nlohmann::json ToJson(const SweepShardRecord& r) {
  return {{"format", kFormat},
          {"manifest", r.manifest},
          {"ids", r.ids},
          {"shard", ToJson(r.shard)},
          {"scenarios", r.scenarios},
          {"margin", r.margin ? nlohmann::json(*r.margin) : nlohmann::json(nullptr)},
          {"solver", r.solver},
          {"vesc_firmware", r.vesc_firmware}};
}

SweepShardRecord SweepShardRecordFromJson(const nlohmann::json& j) {
  try {
    RequireJsonFormat(j, kFormat);
    SweepShardRecord r;
    r.manifest = JsonField(j, "manifest").get<std::string>();
    r.ids = JsonField(j, "ids").get<std::vector<std::string>>();
    r.shard = ShardSpecFromJson(JsonField(j, "shard"));
    r.scenarios = JsonField(j, "scenarios").get<std::vector<std::string>>();
    if (!JsonField(j, "margin").is_null()) r.margin = JsonField(j, "margin").get<double>();
    r.solver = JsonField(j, "solver").get<std::string>();
    r.vesc_firmware = JsonField(j, "vesc_firmware").get<std::string>();
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace ddp::twin
