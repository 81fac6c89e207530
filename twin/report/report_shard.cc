#include "twin/report/report_shard.h"

#include <optional>
#include <stdexcept>

namespace ddp::twin {

namespace {

constexpr const char* kFormat = "ddplan report shard 1";

const nlohmann::json& Field(const nlohmann::json& j, const char* name) {
  if (!j.is_object() || !j.contains(name)) {
    throw std::invalid_argument(std::string("missing field ") + name);
  }
  return j.at(name);
}

}  // namespace

nlohmann::json ToJson(const ReportShardRecord& r) {
  nlohmann::json perturbations = nlohmann::json::array(), results = nlohmann::json::array();
  for (const Perturbation& p : r.perturbations) {
    perturbations.push_back({{"kind", ToString(p.kind)}, {"level", p.level}});
  }
  for (const CaseResult& c : r.results) results.push_back(ToJson(c));
  return {{"format", kFormat}, {"manifest", r.manifest},
          {"ids", r.ids},      {"shard", {{"index", r.shard.index}, {"count", r.shard.count}}},
          {"argv", r.argv},    {"scenarios", r.scenarios},
          {"seeds", r.seeds},  {"perturbations", perturbations},
          {"plots", r.plots},  {"results", results}};
}

ReportShardRecord ReportShardRecordFromJson(const nlohmann::json& j) {
  try {
    if (Field(j, "format") != kFormat) {
      throw std::invalid_argument(std::string("format: expected '") + kFormat + "'");
    }
    ReportShardRecord r;
    r.manifest = Field(j, "manifest").get<std::string>();
    r.ids = Field(j, "ids").get<std::vector<std::string>>();
    const nlohmann::json& shard = Field(j, "shard");
    r.shard = {Field(shard, "index").get<int>(), Field(shard, "count").get<int>()};
    if (r.shard.count < 1 || r.shard.index < 0 || r.shard.index >= r.shard.count) {
      throw std::invalid_argument("shard: expected 0 <= index < count");
    }
    r.argv = Field(j, "argv").get<std::vector<std::string>>();
    r.scenarios = Field(j, "scenarios").get<std::vector<std::string>>();
    r.seeds = Field(j, "seeds").get<int>();
    for (const nlohmann::json& p : Field(j, "perturbations")) {
      const std::string kind = Field(p, "kind").get<std::string>();
      const std::optional<PerturbationKind> k = PerturbationKindFromString(kind);
      if (!k) throw std::invalid_argument("perturbations: unknown kind " + kind);
      r.perturbations.push_back({*k, Field(p, "level").get<double>()});
    }
    r.plots = Field(j, "plots").get<bool>();
    for (const nlohmann::json& c : Field(j, "results")) r.results.push_back(CaseResultFromJson(c));
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(e.what());
  }
}

}  // namespace ddp::twin
