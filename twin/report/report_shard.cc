#include "twin/report/report_shard.h"

#include <optional>
#include <stdexcept>

#include "twin/io/json_field.h"

namespace ddp::twin {

namespace {

constexpr const char* kFormat = "ddplan report shard 1";

}  // namespace

nlohmann::json ToJson(const ReportShardRecord& r) {
  nlohmann::json perturbations = nlohmann::json::array(), results = nlohmann::json::array();
  for (const Perturbation& p : r.perturbations) {
    perturbations.push_back({{"kind", ToString(p.kind)}, {"level", p.level}});
  }
  for (const CaseResult& c : r.results) results.push_back(ToJson(c));
  return {{"format", kFormat}, {"manifest", r.manifest},
          {"ids", r.ids},      {"shard", ToJson(r.shard)},
          {"argv", r.argv},    {"scenarios", r.scenarios},
          {"seeds", r.seeds},  {"perturbations", perturbations},
          {"plots", r.plots},  {"results", results}};
}

ReportShardRecord ReportShardRecordFromJson(const nlohmann::json& j) {
  try {
    RequireJsonFormat(j, kFormat);
    ReportShardRecord r;
    r.manifest = JsonField(j, "manifest").get<std::string>();
    r.ids = JsonField(j, "ids").get<std::vector<std::string>>();
    r.shard = ShardSpecFromJson(JsonField(j, "shard"));
    r.argv = JsonField(j, "argv").get<std::vector<std::string>>();
    r.scenarios = JsonField(j, "scenarios").get<std::vector<std::string>>();
    r.seeds = JsonField(j, "seeds").get<int>();
    for (const nlohmann::json& p : JsonField(j, "perturbations")) {
      const std::string kind = JsonField(p, "kind").get<std::string>();
      const std::optional<PerturbationKind> k = PerturbationKindFromString(kind);
      if (!k) throw std::invalid_argument("perturbations: unknown kind " + kind);
      r.perturbations.push_back({*k, JsonField(p, "level").get<double>()});
    }
    r.plots = JsonField(j, "plots").get<bool>();
    for (const nlohmann::json& c : JsonField(j, "results"))
      r.results.push_back(CaseResultFromJson(c));
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace ddp::twin
