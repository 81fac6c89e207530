#include "twin/episode/run_metrics.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ddp::twin {

namespace {

template <typename T>
nlohmann::json OrNull(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

}  // namespace

TimingSummary Summarize(std::vector<double> samples) {
  TimingSummary s;
  if (samples.empty()) return s;
  std::sort(samples.begin(), samples.end());
  const auto at = [&samples](double q) {
    // nearest-rank percentile
    const size_t rank = static_cast<size_t>(std::ceil(q * static_cast<double>(samples.size())));
    return samples[std::clamp<size_t>(rank, 1, samples.size()) - 1];
  };
  s.median = at(0.5);
  s.p95 = at(0.95);
  s.max = samples.back();
  return s;
}

nlohmann::json ToJson(const RunMetrics& m) {
  nlohmann::json j;
  j["scenario"] = m.scenario;
  j["planner"] = m.planner;
  j["truth"] = m.truth;
  j["collided"] = m.collided;
  j["first_collision_s"] = OrNull(m.first_collision_s);
  j["min_clearance_m"] = m.min_clearance_m;
  j["reached_goal"] = m.reached_goal;
  j["time_to_goal_s"] = OrNull(m.time_to_goal_s);
  j["progress_m"] = m.progress_m;
  j["min_speed_mps"] = m.min_speed_mps;
  j["max_decel_mps2"] = m.max_decel_mps2;
  j["rms_jerk_mps3"] = m.rms_jerk_mps3;
  j["plan_ms"] = {{"median", m.plan_ms.median}, {"p95", m.plan_ms.p95}, {"max", m.plan_ms.max}};
  j["cycles"] = m.cycles;
  j["fallbacks"] = m.fallbacks;
  j["emergencies"] = m.emergencies;
  j["sim_time_s"] = m.sim_time_s;
  j["wall_time_s"] = m.wall_time_s;
  j["solver"] = m.solver;
  j["seed"] = OrNull(m.seed);
  j["min_decision_time_s"] = m.min_decision_time_s;
  j["bridge"] = m.bridge;
  j["estimate"] = m.estimate;
  j["link_lost"] = OrNull(m.link_lost);
  j["max_brake_decel_mps2"] = m.max_brake_decel_mps2;
  j["margins_m"] = m.margins_m;
  j["at_fault_collided"] = m.at_fault_collided;
  j["first_at_fault_collision_s"] = OrNull(m.first_at_fault_collision_s);
  j["at_fault_collisions"] = m.at_fault_collisions;
  j["min_time_to_collision_s"] = OrNull(m.min_time_to_collision_s);
  // only when there is something to say: a run of a healthy controller reads as before
  if (m.controller_stop) j["controller_stop"] = *m.controller_stop;
  if (!m.vesc_faults.empty()) j["vesc_faults"] = m.vesc_faults;
  if (!m.external_inputs.empty()) {
    nlohmann::json& e = j["external_inputs"] = nlohmann::json::object();
    for (const auto& [name, report] : m.external_inputs) e[name] = ToJson(report);
  }
  return j;
}

}  // namespace ddp::twin
