#include "twin/sweep/sweep.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "twin/io/input_error.h"
#include "twin/io/number_format.h"

namespace ddp::twin {

void RequireDistinctNames(const std::vector<Scenario>& scenarios) {
  for (size_t i = 0; i < scenarios.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (scenarios[j].name == scenarios[i].name) {
        throw InputError(scenarios[i].source.string() + ": name: '" + scenarios[i].name +
                         "' is also the name of " + scenarios[j].source.string() +
                         " (scenario names must differ within one command)");
      }
    }
  }
}

namespace {

// The scenario under each of its truths (combinations of the agents' futures, last agent
// fastest).
std::vector<Scenario> Truths(const Scenario& sc) {
  std::vector<Scenario> truths;
  // odometer over the agents' futures
  std::vector<int> pick(sc.agents.size(), 0);
  while (true) {
    Scenario s = sc;
    for (size_t i = 0; i < s.agents.size(); ++i) s.agents[i].truth = pick[i];
    truths.push_back(std::move(s));
    int i = static_cast<int>(pick.size()) - 1;
    while (i >= 0 && ++pick[i] == static_cast<int>(sc.agents[i].futures.size())) {
      pick[i] = 0;
      --i;
    }
    if (i < 0) break;
  }
  return truths;
}

// The planners whose runs e's relative checks compare with (time_to_goal_vs, any_of's too).
void AddPeers(const Expectation& e, std::set<std::string>* planners) {
  if (e.time_to_goal_vs) planners->insert(e.time_to_goal_vs->planner);
  for (const Expectation& alt : e.any_of) AddPeers(alt, planners);
}

}  // namespace

std::vector<SweepCase> EnumerateSweep(const std::vector<Scenario>& scenarios) {
  std::vector<SweepCase> cases;
  for (const Scenario& sc : scenarios) {
    for (const Scenario& s : Truths(sc)) {
      for (planner::PlannerKind k : planner::kAllPlanners) cases.emplace_back(s, k);
    }
  }
  return cases;
}

std::vector<SweepCase> EnumerateRobustness(const std::vector<Scenario>& scenarios) {
  std::vector<SweepCase> cases;
  for (const Scenario& sc : scenarios) {
    std::vector<RunPerturbation> perturbations;
    for (const Expectation& e : sc.expectations) {
      if (e.perturbation.Any() && std::find(perturbations.begin(), perturbations.end(),
                                            e.perturbation) == perturbations.end()) {
        perturbations.push_back(e.perturbation);
      }
    }
    if (perturbations.empty()) continue;
    const std::vector<Scenario> truths = Truths(sc);
    for (const RunPerturbation& p : perturbations) {
      for (const Scenario& s : truths) {
        std::set<std::string> planners;  // the runs this truth needs under p
        const std::map<std::string, std::string> truth = s.TruthMap();
        for (const Expectation& e : sc.expectations) {
          if (e.perturbation != p) continue;
          bool applies = false;
          for (planner::PlannerKind k : planner::kAllPlanners) {
            if (e.AppliesTo(planner::ToString(k), truth)) {
              planners.insert(planner::ToString(k));
              applies = true;
            }
          }
          if (applies) AddPeers(e, &planners);
        }
        for (planner::PlannerKind k : planner::kAllPlanners) {
          if (planners.count(planner::ToString(k)) > 0) cases.emplace_back(s, k, p);
        }
      }
    }
  }
  return cases;
}

ObservationNoise ScaleObservationNoise(ObservationNoise n, double k) {
  if (n.position == 0.0 && n.heading == 0.0) {
    n = {kReferenceObservationNoise, kReferenceObservationNoise};
  }
  n.position *= k;
  n.heading *= k;
  return n;
}

void ApplyPerturbation(const RunPerturbation& p, Scenario* sc, EpisodeOptions* opt) {
  if (p.noise_scale)
    sc->observation_noise = ScaleObservationNoise(sc->observation_noise, *p.noise_scale);
  if (p.shift_s) opt->truth_deviation.time_shift_s = *p.shift_s;
  if (p.speed_scale) opt->truth_deviation.speed_scale = *p.speed_scale;
  if (p.latency_s) opt->vesc.actuation_latency = *p.latency_s;
}

std::vector<SweepCase> Shard(std::vector<SweepCase> cases, int shard, int n) {
  std::vector<SweepCase> out;
  for (size_t i = 0; i < cases.size(); ++i) {
    if (static_cast<int>(i % static_cast<size_t>(n)) == shard) out.push_back(std::move(cases[i]));
  }
  return out;
}

namespace {

std::string Bool(bool b) { return b ? "true" : "false"; }

// The run of `planner` with the same scenario, truth and seed as m, if the sweep has it.
const RunMetrics* Peer(const std::vector<RunMetrics>& sweep, const RunMetrics& m,
                       const std::string& planner) {
  for (const RunMetrics& r : sweep) {
    if (r.planner == planner && r.scenario == m.scenario && r.truth == m.truth &&
        r.seed == m.seed) {
      return &r;
    }
  }
  return nullptr;
}

// The checks of e that m violates (one message each); *unchecked when a relative check has
// no other run to compare with.
std::vector<std::string> Violations(const Expectation& e, const RunMetrics& m,
                                    const std::vector<RunMetrics>& sweep, std::string* unchecked) {
  std::vector<std::string> why;
  if (e.collided && *e.collided != m.collided) {
    why.push_back("collided is " + Bool(m.collided) + ", expected " + Bool(*e.collided));
  }
  if (e.at_fault_collided && *e.at_fault_collided != m.at_fault_collided) {
    why.push_back("at_fault_collided is " + Bool(m.at_fault_collided) + ", expected " +
                  Bool(*e.at_fault_collided));
  }
  if (e.min_time_to_collision_s && m.min_time_to_collision_s &&
      !(*m.min_time_to_collision_s >= *e.min_time_to_collision_s)) {
    why.push_back("min_time_to_collision_s " + FormatGeneral(*m.min_time_to_collision_s) + " < " +
                  FormatGeneral(*e.min_time_to_collision_s));
  }
  if (e.reached_goal && *e.reached_goal != m.reached_goal) {
    why.push_back("reached_goal is " + Bool(m.reached_goal) + ", expected " +
                  Bool(*e.reached_goal));
  }
  if (e.min_clearance_m && !(m.min_clearance_m >= *e.min_clearance_m)) {
    why.push_back("min_clearance_m " + FormatGeneral(m.min_clearance_m) + " < " +
                  FormatGeneral(*e.min_clearance_m));
  }
  if (e.max_time_to_goal_s && !(m.time_to_goal_s && *m.time_to_goal_s <= *e.max_time_to_goal_s)) {
    why.push_back("time_to_goal_s " +
                  (m.time_to_goal_s ? FormatGeneral(*m.time_to_goal_s) : "none") + " > " +
                  FormatGeneral(*e.max_time_to_goal_s));
  }
  if (e.min_speed_at_least_mps && !(m.min_speed_mps >= *e.min_speed_at_least_mps)) {
    why.push_back("min_speed_mps " + FormatGeneral(m.min_speed_mps) + " < " +
                  FormatGeneral(*e.min_speed_at_least_mps));
  }
  if (e.stopped && *e.stopped != (m.min_speed_mps <= kStoppedSpeedMps)) {
    why.push_back("stopped is " + Bool(!*e.stopped) + " (min_speed_mps " +
                  FormatGeneral(m.min_speed_mps) + "), expected " + Bool(*e.stopped));
  }
  if (e.max_brake_decel_at_most_mps2 &&
      !(m.max_brake_decel_mps2 <= *e.max_brake_decel_at_most_mps2)) {
    why.push_back("max_brake_decel_mps2 " + FormatGeneral(m.max_brake_decel_mps2) + " > " +
                  FormatGeneral(*e.max_brake_decel_at_most_mps2));
  }
  if (e.max_brake_decel_at_least_mps2 &&
      !(m.max_brake_decel_mps2 >= *e.max_brake_decel_at_least_mps2)) {
    why.push_back("max_brake_decel_mps2 " + FormatGeneral(m.max_brake_decel_mps2) + " < " +
                  FormatGeneral(*e.max_brake_decel_at_least_mps2));
  }
  if (e.time_to_goal_vs) {
    const TimeToGoalVs& vs = *e.time_to_goal_vs;
    const RunMetrics* other = Peer(sweep, m, vs.planner);
    if (other == nullptr) {
      *unchecked = "time_to_goal_vs " + vs.planner + ": no " + vs.planner +
                   " run of the same truth and seed in this sweep";
    } else if (!m.time_to_goal_s) {
      why.push_back("time_to_goal_s none, expected at most " + FormatGeneral(vs.at_most_ratio) +
                    " x " + vs.planner + "'s");
    } else if (other->time_to_goal_s &&
               !(*m.time_to_goal_s <= vs.at_most_ratio * *other->time_to_goal_s)) {
      // the other planner not reaching the goal at all is later than any time
      why.push_back("time_to_goal_s " + FormatGeneral(*m.time_to_goal_s) + " > " +
                    FormatGeneral(vs.at_most_ratio) + " x " + vs.planner + "'s " +
                    FormatGeneral(*other->time_to_goal_s));
    }
  }
  if (!e.any_of.empty()) {
    std::vector<std::string> each;
    bool held = false;
    for (const Expectation& alt : e.any_of) {
      std::string alt_unchecked;
      const std::vector<std::string> v = Violations(alt, m, sweep, &alt_unchecked);
      if (!alt_unchecked.empty() && unchecked->empty()) *unchecked = alt_unchecked;
      if (v.empty() && alt_unchecked.empty()) held = true;
      std::string joined;
      for (const std::string& w : v) joined += (joined.empty() ? "" : " and ") + w;
      if (!joined.empty()) each.push_back(joined);
    }
    if (held) {
      unchecked->clear();
    } else if (unchecked->empty()) {
      std::string joined;
      for (const std::string& w : each) joined += (joined.empty() ? "" : "; or ") + w;
      why.push_back("none of any_of holds: " + joined);
    }
  }
  return why;
}

}  // namespace

ExpectationReport CheckExpectations(const Scenario& sc, const RunMetrics& m,
                                    const std::vector<RunMetrics>& sweep,
                                    const RunPerturbation& perturbation) {
  ExpectationReport report;
  for (const Expectation& e : sc.expectations) {
    if (e.perturbation != perturbation || !e.AppliesTo(m.planner, m.truth)) continue;
    std::string unchecked;
    const std::vector<std::string> why = Violations(e, m, sweep, &unchecked);
    if (!why.empty()) {
      std::string w;
      for (const std::string& x : why) w += (w.empty() ? "" : "; ") + x;
      report.failed.push_back(w);
    }
    if (!unchecked.empty()) report.unchecked.push_back(unchecked);
  }
  return report;
}

std::vector<std::string> FailedExpectations(const Scenario& sc, const RunMetrics& m) {
  return CheckExpectations(sc, m, {}).failed;
}

}  // namespace ddp::twin
