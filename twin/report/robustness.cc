#include "twin/report/robustness.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include "twin/io/number_format.h"

namespace ddp::twin {

std::string DescribePerturbation(const std::string& kind, double level) {
  if (kind == "none") return "none (the scenarios as written)";
  if (kind == "noise") return "observation noise × " + FormatGeneral(level);
  if (kind == "shift") {
    return "truth " + FormatGeneral(std::abs(level)) + " s " + (level >= 0 ? "later" : "sooner");
  }
  if (kind == "speed") {
    const double pct = std::round(100.0 * (level - 1.0));
    return "truth " + FormatGeneral(std::abs(pct)) + " % " + (level >= 1.0 ? "faster" : "slower");
  }
  if (kind == "latency") return "actuation latency " + FormatGeneral(level) + " s";
  return kind + " " + FormatGeneral(level);
}

std::vector<RobustnessRow> ComputeRobustness(const std::vector<ReportRun>& runs) {
  using Key = std::pair<std::string, double>;
  std::vector<Key> order;
  struct Counts {
    size_t n = 0, collided = 0, emergency = 0, fallback = 0, goal = 0;
    std::vector<double> clearance;
  };
  std::map<std::tuple<std::string, double, std::string>, Counts> counts;
  for (const ReportRun& r : runs) {
    const Key key{r.perturbation, r.level};
    if (std::find(order.begin(), order.end(), key) == order.end()) order.push_back(key);
    Counts& c = counts[{r.perturbation, r.level, r.planner}];
    ++c.n;
    c.collided += r.collided;
    c.emergency += r.emergencies > 0;
    c.fallback += r.fallbacks > 0;
    c.goal += r.reached_goal;
    if (std::isfinite(r.min_clearance_m)) c.clearance.push_back(r.min_clearance_m);
  }
  std::vector<RobustnessRow> rows;
  for (const Key& key : order) {
    for (const char* planner : {"multi", "most_likely", "conservative"}) {
      const auto it = counts.find({key.first, key.second, planner});
      if (it == counts.end()) continue;
      const Counts& c = it->second;
      rows.push_back({key.first, key.second, planner, RateWithCi(c.collided, c.n),
                      RateWithCi(c.emergency, c.n), RateWithCi(c.fallback, c.n),
                      RateWithCi(c.goal, c.n), MeanWithCi(c.clearance)});
    }
  }
  return rows;
}

}  // namespace ddp::twin
