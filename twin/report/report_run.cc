#include "twin/report/report_run.h"

#include <limits>
#include <map>
#include <stdexcept>
#include <string>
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

// a number that JSON wrote as null when it was not finite
double Number(const nlohmann::json& j, const char* name,
              double if_null = std::numeric_limits<double>::quiet_NaN()) {
  const nlohmann::json& v = Field(j, name);
  return v.is_null() ? if_null : v.get<double>();
}

template <typename T>
nlohmann::json OrNull(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

RunMetrics RunMetricsFromJson(const nlohmann::json& j) {
  RunMetrics m;
  m.scenario = Field(j, "scenario").get<std::string>();
  m.planner = Field(j, "planner").get<std::string>();
  m.truth = Field(j, "truth").get<std::map<std::string, std::string>>();
  m.collided = Field(j, "collided").get<bool>();
  m.first_collision_s = Optional<double>(j, "first_collision_s");
  m.min_clearance_m = Number(j, "min_clearance_m", std::numeric_limits<double>::infinity());
  m.reached_goal = Field(j, "reached_goal").get<bool>();
  m.time_to_goal_s = Optional<double>(j, "time_to_goal_s");
  m.progress_m = Number(j, "progress_m");
  m.min_speed_mps = Number(j, "min_speed_mps");
  m.max_decel_mps2 = Number(j, "max_decel_mps2");
  m.rms_jerk_mps3 = Number(j, "rms_jerk_mps3");
  const nlohmann::json& plan_ms = Field(j, "plan_ms");
  m.plan_ms = {Number(plan_ms, "median"), Number(plan_ms, "p95"), Number(plan_ms, "max")};
  m.cycles = Field(j, "cycles").get<int>();
  m.fallbacks = Field(j, "fallbacks").get<int>();
  m.emergencies = Field(j, "emergencies").get<int>();
  m.sim_time_s = Number(j, "sim_time_s");
  m.wall_time_s = Number(j, "wall_time_s");
  m.solver = Field(j, "solver").get<std::string>();
  m.seed = Optional<std::uint64_t>(j, "seed");
  m.min_decision_time_s = Number(j, "min_decision_time_s");
  m.bridge = Field(j, "bridge").get<std::string>();
  m.estimate = Field(j, "estimate").get<std::string>();
  m.link_lost = Optional<std::string>(j, "link_lost");
  m.max_brake_decel_mps2 = Number(j, "max_brake_decel_mps2");
  m.margins_m = Field(j, "margins_m").get<std::map<std::string, double>>();
  m.at_fault_collided = Field(j, "at_fault_collided").get<bool>();
  m.first_at_fault_collision_s = Optional<double>(j, "first_at_fault_collision_s");
  m.at_fault_collisions = Field(j, "at_fault_collisions").get<int>();
  m.min_time_to_collision_s = Optional<double>(j, "min_time_to_collision_s");
  return m;
}

nlohmann::json ToJson(const ReportRun& run) {
  nlohmann::json j = ToJson(run.metrics);
  j["report"] = {{"seed_index", run.seed_index},
                 {"seed", run.seed},
                 {"perturbation", ToString(run.perturbation.kind)},
                 {"level", run.perturbation.level},
                 {"truth_probability", run.truth_probability},
                 {"likely_truth", run.likely_truth},
                 {"a_min", run.a_min},
                 {"reveal_s", OrNull(run.reveal_s)},
                 {"speed_at_reveal_mps", OrNull(run.speed_at_reveal_mps)}};
  if (!run.id.empty()) j["report"]["id"] = run.id;
  return j;
}

ReportRun ReportRunFromJson(const nlohmann::json& j) {
  ReportRun run;
  run.metrics = RunMetricsFromJson(j);
  const nlohmann::json& r = Field(j, "report");
  run.seed_index = Field(r, "seed_index").get<int>();
  run.seed = Field(r, "seed").get<std::uint64_t>();
  const std::string kind = Field(r, "perturbation").get<std::string>();
  const std::optional<PerturbationKind> k = PerturbationKindFromString(kind);
  if (!k) throw std::invalid_argument("run: unknown perturbation " + kind);
  run.perturbation = {*k, Field(r, "level").get<double>()};
  run.truth_probability = Field(r, "truth_probability").get<double>();
  run.likely_truth = Field(r, "likely_truth").get<bool>();
  run.a_min = Field(r, "a_min").get<double>();
  run.reveal_s = Optional<double>(r, "reveal_s");
  run.speed_at_reveal_mps = Optional<double>(r, "speed_at_reveal_mps");
  if (r.contains("id")) run.id = r.at("id").get<std::string>();
  return run;
}

}  // namespace ddp::twin
