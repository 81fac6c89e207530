#include "twin/sweep.h"

#include <sstream>
#include <utility>

namespace ddp::twin {

std::vector<SweepCase> EnumerateSweep(const std::vector<Scenario>& scenarios) {
  std::vector<SweepCase> cases;
  for (const Scenario& sc : scenarios) {
    // odometer over the agents' futures
    std::vector<int> pick(sc.agents.size(), 0);
    while (true) {
      Scenario s = sc;
      for (size_t i = 0; i < s.agents.size(); ++i) s.agents[i].truth = pick[i];
      for (planner::PlannerKind k :
           {planner::PlannerKind::kMulti, planner::PlannerKind::kMostLikely,
            planner::PlannerKind::kConservative}) {
        cases.push_back({s, k});
      }
      int i = static_cast<int>(pick.size()) - 1;
      while (i >= 0 && ++pick[i] == static_cast<int>(sc.agents[i].futures.size())) {
        pick[i] = 0;
        --i;
      }
      if (i < 0) break;
    }
  }
  return cases;
}

std::vector<SweepCase> Shard(std::vector<SweepCase> cases, int shard, int n) {
  std::vector<SweepCase> out;
  for (size_t i = 0; i < cases.size(); ++i) {
    if (static_cast<int>(i % static_cast<size_t>(n)) == shard) out.push_back(std::move(cases[i]));
  }
  return out;
}

std::vector<std::string> FailedExpectations(const Scenario& sc, const RunMetrics& m) {
  std::vector<std::string> failed;
  for (const Expectation& e : sc.expectations) {
    if (!e.AppliesTo(m.planner, m.truth)) continue;
    std::ostringstream why;
    if (e.collided && *e.collided != m.collided) {
      why << "collided is " << (m.collided ? "true" : "false") << ", expected "
          << (*e.collided ? "true" : "false") << "; ";
    }
    if (e.reached_goal && *e.reached_goal != m.reached_goal) {
      why << "reached_goal is " << (m.reached_goal ? "true" : "false") << ", expected "
          << (*e.reached_goal ? "true" : "false") << "; ";
    }
    if (e.min_clearance_m && !(m.min_clearance_m >= *e.min_clearance_m)) {
      why << "min_clearance_m " << m.min_clearance_m << " < " << *e.min_clearance_m << "; ";
    }
    if (e.max_time_to_goal_s && !(m.time_to_goal_s && *m.time_to_goal_s <= *e.max_time_to_goal_s)) {
      why << "time_to_goal_s "
          << (m.time_to_goal_s ? std::to_string(*m.time_to_goal_s) : std::string("none")) << " > "
          << *e.max_time_to_goal_s << "; ";
    }
    std::string w = why.str();
    if (!w.empty()) failed.push_back(w.substr(0, w.size() - 2));
  }
  return failed;
}

}  // namespace ddp::twin
