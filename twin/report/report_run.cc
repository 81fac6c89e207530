#include "twin/report/report_run.h"

#include <limits>
#include <stdexcept>
#include <utility>

namespace ddp::twin {

namespace {

const nlohmann::json& Field(const nlohmann::json& j, const char* name) {
  if (!j.is_object() || !j.contains(name)) {
    throw std::invalid_argument(std::string("run: missing field ") + name);
  }
  return j.at(name);
}

template <typename T>
std::optional<T> Optional(const nlohmann::json& j, const char* name) {
  const nlohmann::json& v = Field(j, name);
  if (v.is_null()) return std::nullopt;
  return v.get<T>();
}

template <typename T>
nlohmann::json OrNull(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

std::string ReportRun::TruthText() const {
  std::string s;
  for (const auto& [agent, future] : truth) s += (s.empty() ? "" : ",") + agent + "=" + future;
  return s.empty() ? "-" : s;
}

void SetOutcome(ReportRun& run, const nlohmann::json& m) {
  run.scenario = Field(m, "scenario").get<std::string>();
  run.planner = Field(m, "planner").get<std::string>();
  run.truth = Field(m, "truth").get<std::map<std::string, std::string>>();
  run.collided = Field(m, "collided").get<bool>();
  run.min_clearance_m = Field(m, "min_clearance_m").is_null()
                            ? std::numeric_limits<double>::infinity()
                            : Field(m, "min_clearance_m").get<double>();
  run.reached_goal = Field(m, "reached_goal").get<bool>();
  run.time_to_goal_s = Optional<double>(m, "time_to_goal_s");
  run.brake_decel_mps2 = m.contains("max_brake_decel_mps2")
                             ? m.at("max_brake_decel_mps2").get<double>()
                             : Field(m, "max_decel_mps2").get<double>();
  run.min_speed_mps = Field(m, "min_speed_mps").get<double>();
  run.fallbacks = Field(m, "fallbacks").get<int>();
  run.emergencies = Field(m, "emergencies").get<int>();
  run.metrics = m;
}

nlohmann::json ToJson(const ReportRun& run) {
  nlohmann::json j = run.metrics;
  j["report"] = {{"seed_index", run.seed_index},
                 {"seed", run.seed},
                 {"perturbation", run.perturbation},
                 {"level", run.level},
                 {"truth_probability", run.truth_probability},
                 {"likely_truth", run.likely_truth},
                 {"a_min", run.a_min},
                 {"reveal_s", OrNull(run.reveal_s)},
                 {"speed_at_reveal_mps", OrNull(run.speed_at_reveal_mps)}};
  return j;
}

ReportRun ReportRunFromJson(const nlohmann::json& j) {
  ReportRun run;
  nlohmann::json metrics = j;
  const nlohmann::json r = Field(j, "report");
  metrics.erase("report");
  SetOutcome(run, metrics);
  run.seed_index = Field(r, "seed_index").get<int>();
  run.seed = Field(r, "seed").get<std::uint64_t>();
  run.perturbation = Field(r, "perturbation").get<std::string>();
  run.level = Field(r, "level").get<double>();
  run.truth_probability = Field(r, "truth_probability").get<double>();
  run.likely_truth = Field(r, "likely_truth").get<bool>();
  run.a_min = Field(r, "a_min").get<double>();
  run.reveal_s = Optional<double>(r, "reveal_s");
  run.speed_at_reveal_mps = Optional<double>(r, "speed_at_reveal_mps");
  return run;
}

}  // namespace ddp::twin
