#include "twin/sweep/sweep_table.h"

#include <algorithm>
#include <iomanip>

#include "twin/io/number_format.h"
#include "twin/scenario/truth_text.h"

namespace ddp::twin {

SweepVerdicts JudgeSweep(const std::vector<SweepCase>& cases, const std::vector<RunMetrics>& runs,
                         const std::vector<std::string>& ids, std::ostream& out) {
  SweepVerdicts v;
  int& failed = v.failed;
  int& unchecked = v.unchecked;
  // a run's truth, and the perturbation it was made under
  const auto truth_text = [](const SweepCase& c) {
    return TruthText(c.scenario.TruthMap()) +
           (c.perturbation.Any() ? " @ " + c.perturbation.Describe() : "");
  };
  // the truth column is as wide as the widest truth of this sweep
  size_t truth_w = 6;
  for (const SweepCase& c : cases) truth_w = std::max(truth_w, truth_text(c).size() + 2);
  const int tw = static_cast<int>(truth_w);
  out << std::left << std::setw(24) << "scenario" << std::setw(14) << "planner" << std::setw(tw)
      << "truth" << std::setw(9) << "collided" << std::setw(9) << "at_fault" << std::setw(8)
      << "goal" << std::setw(10) << "clear_m" << std::setw(8) << "ttc_s" << std::setw(9) << "t_goal"
      << std::setw(8) << "v_min" << std::setw(8) << "brake"
      << "result\n";
  for (size_t i = 0; i < cases.size(); ++i) {
    const RunMetrics& m = runs[i];
    const RunPerturbation& p = cases[i].perturbation;
    // a relative expectation compares with runs made under the same perturbation
    std::vector<RunMetrics> peers;
    for (size_t k = 0; k < cases.size(); ++k) {
      if (cases[k].perturbation == p) peers.push_back(runs[k]);
    }
    const ExpectationReport check = CheckExpectations(cases[i].scenario, m, peers, p);
    const std::vector<std::string>& why = check.failed;
    failed += !why.empty();
    unchecked += !check.unchecked.empty();
    nlohmann::json j = ToJson(m);
    j["id"] = ids[i];
    if (p.Any()) j["perturbation"] = p.Describe();
    j["expectations_failed"] = why;
    j["expectations_unchecked"] = check.unchecked;
    v.runs.push_back(j);
    out << std::left << std::setw(24) << m.scenario << std::setw(14) << m.planner << std::setw(tw)
        << truth_text(cases[i]) << std::setw(9) << (m.collided ? "YES" : "no") << std::setw(9)
        << (m.at_fault_collided ? "YES" : "no") << std::setw(8) << (m.reached_goal ? "yes" : "no")
        << std::setw(10) << FormatFixed(m.min_clearance_m) << std::setw(8)
        << (m.min_time_to_collision_s ? FormatFixed(*m.min_time_to_collision_s) : std::string("-"))
        << std::setw(9) << (m.time_to_goal_s ? FormatFixed(*m.time_to_goal_s) : std::string("-"))
        << std::setw(8) << FormatFixed(m.min_speed_mps) << std::setw(8)
        << FormatFixed(m.max_brake_decel_mps2) << (why.empty() ? "ok" : "FAIL: " + why.front())
        << "\n";
    for (size_t k = 1; k < why.size(); ++k) out << std::setw(tw + 107) << "" << why[k] << "\n";
  }
  out << cases.size() - failed << " passed, " << failed << " failed";
  if (unchecked > 0) {
    out << " (" << unchecked << " with relative expectations unchecked: their other run "
        << "is in another shard)";
  }
  out << "\n";
  return v;
}

}  // namespace ddp::twin
