#include "twin/report/robustness.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <tuple>

namespace ddp::twin {

std::vector<RobustnessRow> ComputeRobustness(const std::vector<ReportRun>& runs) {
  std::vector<Perturbation> order;
  struct Counts {
    size_t n = 0, collided = 0, at_fault = 0, emergency = 0, fallback = 0, goal = 0, ttc = 0;
    std::vector<double> clearance;
    std::optional<double> min_ttc;
  };
  std::map<std::tuple<PerturbationKind, double, std::string>, Counts> counts;
  for (const ReportRun& r : runs) {
    const Perturbation& p = r.perturbation;
    if (std::find(order.begin(), order.end(), p) == order.end()) order.push_back(p);
    Counts& c = counts[{p.kind, p.level, r.metrics.planner}];
    ++c.n;
    c.collided += r.metrics.collided;
    c.at_fault += r.metrics.at_fault_collided;
    c.emergency += r.metrics.emergencies > 0;
    c.fallback += r.metrics.fallbacks > 0;
    c.goal += r.metrics.reached_goal;
    if (std::isfinite(r.metrics.min_clearance_m)) c.clearance.push_back(r.metrics.min_clearance_m);
    if (const std::optional<double>& t = r.metrics.min_time_to_collision_s) {
      ++c.ttc;
      c.min_ttc = std::min(c.min_ttc.value_or(*t), *t);
    }
  }
  std::vector<RobustnessRow> rows;
  for (const Perturbation& p : order) {
    for (const planner::PlannerKind planner : planner::kAllPlanners) {
      const auto it = counts.find({p.kind, p.level, planner::ToString(planner)});
      if (it == counts.end()) continue;
      const Counts& c = it->second;
      rows.push_back({p, planner, RateWithCi(c.collided, c.n), RateWithCi(c.at_fault, c.n),
                      RateWithCi(c.emergency, c.n), RateWithCi(c.fallback, c.n),
                      RateWithCi(c.goal, c.n), MeanWithCi(c.clearance), c.min_ttc,
                      RateWithCi(c.ttc, c.n)});
    }
  }
  return rows;
}

}  // namespace ddp::twin
