#include "planner/io/plan_json.h"

#include <vector>

namespace ddp::planner {

namespace {

nlohmann::json Vector(const Eigen::VectorXd& v) {
  return nlohmann::json(std::vector<double>(v.data(), v.data() + v.size()));
}

}  // namespace

nlohmann::json PlanToJson(const Plan& plan) {
  nlohmann::json j;
  j["status"] = ToString(plan.status);
  j["planner"] = ToString(plan.planner);
  j["dt"] = plan.horizon.dt;
  j["steps"] = plan.horizon.steps;
  j["decision_step"] = plan.decision_step;
  j["cost"] = plan.cost;
  nlohmann::json stats;
  stats["basins"] = plan.stats.basins;
  stats["basins_cut"] = plan.stats.basins_cut;
  stats["problems"] = plan.stats.problems;
  stats["problems_solved"] = plan.stats.problems_solved;
  stats["qp_solves"] = plan.stats.qp_solves;
  stats["solve_ms"] = plan.stats.solve_ms;
  stats["solver"] = plan.stats.solver;
  stats["reveal_step"] = plan.stats.reveal_step;
  stats["dropped_futures"] = plan.stats.dropped_futures;
  stats["rest_wait"] = plan.stats.rest_wait;
  if (!plan.stats.failsafe.empty()) {
    // only a caller that asked for a fail-safe (the stack) has these: `plan` output is unchanged
    stats["failsafe"] = plan.stats.failsafe;
    stats["failsafe_branch"] = plan.stats.failsafe_branch;
    stats["failsafe_step"] = plan.stats.failsafe_step;
  }
  j["stats"] = stats;
  nlohmann::json branches = nlohmann::json::array();
  for (const PlanBranch& b : plan.branches) {
    nlohmann::json jb;
    jb["future"] = b.future;
    jb["probability"] = b.probability;
    jb["input_probability"] = b.input_probability;
    jb["dropped"] = b.dropped;
    nlohmann::json d = nlohmann::json::array();
    for (Side s : b.decisions) d.push_back(ToString(s));
    jb["decisions"] = d;
    jb["s"] = Vector(b.trajectory.s);
    jb["v"] = Vector(b.trajectory.v);
    jb["a"] = Vector(b.trajectory.a);
    jb["j"] = Vector(b.trajectory.j);
    branches.push_back(std::move(jb));
  }
  j["branches"] = std::move(branches);
  return j;
}

}  // namespace ddp::planner
