#include "twin/report/report_case.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <utility>

#include "planner/stack/autonomy_stack.h"
#include "twin/episode/episode.h"
#include "twin/episode/reveal_detector.h"
#include "twin/sweep/sweep.h"

namespace ddp::twin {

namespace {

// The truth's joint prior, and whether no joint future is more probable.
std::pair<double, bool> TruthProbability(const Scenario& sc) {
  double p = 1.0, best = 1.0;
  for (const ScenarioAgent& a : sc.agents) {
    p *= a.Truth().probability;
    double m = 0.0;
    for (const AgentFuture& f : a.futures) m = std::max(m, f.probability);
    best *= m;
  }
  return {p, p >= best * (1.0 - 1e-9)};
}

Scenario Perturbed(Scenario sc, const Perturbation& p) {
  if (p.kind == PerturbationKind::kNoise) {
    sc.observation_noise = ScaleObservationNoise(sc.observation_noise, p.level);
  }
  return sc;
}

StSnapshot Snap(const planner::StackWatch& w, double t) {
  StSnapshot s;
  s.t = t;
  s.dt = w.plan.horizon.dt;
  s.decision_step = w.plan.decision_step;
  for (const planner::Future& f : w.problem.futures) {
    StSnapshot::FutureBands bands{f.name, f.probability, {}};
    for (const planner::StObstacle& o : f.obstacles) bands.obstacles.push_back(o.samples);
    s.futures.push_back(std::move(bands));
  }
  for (const planner::PlanBranch& b : w.plan.branches) {
    const Eigen::VectorXd& v = b.trajectory.s;
    s.branches.push_back({b.future, std::vector<double>(v.data(), v.data() + v.size())});
  }
  return s;
}

nlohmann::json ToJson(const StSnapshot& s) {
  nlohmann::json futures = nlohmann::json::array(), branches = nlohmann::json::array();
  for (const StSnapshot::FutureBands& f : s.futures) {
    nlohmann::json obstacles = nlohmann::json::array();
    for (const auto& samples : f.obstacles) {
      nlohmann::json o = nlohmann::json::array();
      for (const planner::BandSample& b : samples) o.push_back({b.t, b.s_lo, b.s_hi});
      obstacles.push_back(o);
    }
    futures.push_back({{"name", f.name}, {"probability", f.probability}, {"obstacles", obstacles}});
  }
  for (const StSnapshot::Branch& b : s.branches) {
    branches.push_back({{"future", b.future}, {"s", b.s}});
  }
  return {{"t", s.t},
          {"dt", s.dt},
          {"decision_step", s.decision_step},
          {"futures", futures},
          {"branches", branches}};
}

StSnapshot SnapshotFromJson(const nlohmann::json& j) {
  StSnapshot s;
  s.t = j.at("t").get<double>();
  s.dt = j.at("dt").get<double>();
  s.decision_step = j.at("decision_step").get<int>();
  for (const nlohmann::json& f : j.at("futures")) {
    StSnapshot::FutureBands bands{f.at("name").get<std::string>(),
                                  f.at("probability").get<double>(), {}};
    for (const nlohmann::json& o : f.at("obstacles")) {
      std::vector<planner::BandSample> samples;
      for (const nlohmann::json& b : o) samples.push_back({b[0], b[1], b[2]});
      bands.obstacles.push_back(std::move(samples));
    }
    s.futures.push_back(std::move(bands));
  }
  for (const nlohmann::json& b : j.at("branches")) {
    s.branches.push_back({b.at("future").get<std::string>(), b.at("s").get<std::vector<double>>()});
  }
  return s;
}

}  // namespace

std::vector<ReportCase> EnumerateReport(const std::vector<Scenario>& scenarios, int seeds,
                                        const std::vector<Perturbation>& perturbations) {
  const std::vector<SweepCase> sweep = EnumerateSweep(scenarios);
  std::vector<Perturbation> all{Perturbation{}};
  all.insert(all.end(), perturbations.begin(), perturbations.end());
  std::vector<ReportCase> cases;
  size_t group = 0;
  for (const Perturbation& p : all) {
    // the sweep lists each scenario × truth as its planners, one after the other
    const size_t planners = planner::kAllPlanners.size();
    for (size_t i = 0; i + planners <= sweep.size(); i += planners) {
      for (int k = 0; k < seeds; ++k, ++group) {
        for (size_t j = i; j < i + planners; ++j) {
          const Scenario& sc = sweep[j].scenario;
          const std::uint64_t seed = sc.seed.value_or(0) + static_cast<std::uint64_t>(k);
          const bool trace = p.kind == PerturbationKind::kNone && k == 0;
          cases.push_back({sc, sweep[j].planner, k, seed, p, trace, group, {}});
        }
      }
    }
  }
  return cases;
}

std::vector<ReportCase> ShardReport(std::vector<ReportCase> cases, int shard, int n) {
  std::vector<ReportCase> out;
  for (ReportCase& c : cases) {
    if (static_cast<int>(c.group % static_cast<size_t>(n)) == shard) out.push_back(std::move(c));
  }
  return out;
}

CaseResult RunReportCase(const ReportCase& c, const std::filesystem::path& models_dir,
                         const std::string& solver) {
  const Scenario sc = Perturbed(c.scenario, c.perturbation);
  EpisodeOptions opt;
  opt.planner = c.planner;
  opt.solver = solver;
  opt.seed = c.seed;
  switch (c.perturbation.kind) {
    case PerturbationKind::kShift:
      opt.truth_deviation.time_shift_s = c.perturbation.level;
      break;
    case PerturbationKind::kSpeed:
      opt.truth_deviation.speed_scale = c.perturbation.level;
      break;
    case PerturbationKind::kLatency:
      opt.vesc.actuation_latency = c.perturbation.level;
      break;
    case PerturbationKind::kNone:
    case PerturbationKind::kNoise:  // the scenario's (Perturbed)
      break;
  }

  CaseResult result;
  ReportRun& run = result.run;
  double last_speed = sc.ego.speed;
  RevealDetector reveal;
  if (c.trace) result.speed.emplace_back(0.0, last_speed);
  opt.on_tick = [&](const World& world, double t) {
    last_speed = world.Ego().speed;
    if (c.trace) result.speed.emplace_back(t, last_speed);
  };
  opt.on_stack = [&](const planner::AutonomyStack& stack, double t) {
    const planner::StackWatch& w = stack.watch();
    switch (reveal.Observe(w, t)) {
      case RevealDetector::Tick::kUncertain:
        if (c.trace) result.st = Snap(w, t);  // the last plan before the reveal, so far
        break;
      case RevealDetector::Tick::kReveal:
        run.reveal_s = t;
        run.speed_at_reveal_mps = last_speed;
        break;
      case RevealDetector::Tick::kOther:
        break;
    }
  };
  run.metrics = RunEpisode(sc, models_dir, opt);
  run.seed_index = c.seed_index;
  run.seed = c.seed;
  run.id = c.id;
  run.perturbation = c.perturbation;
  std::tie(run.truth_probability, run.likely_truth) = TruthProbability(c.scenario);
  run.a_min = sc.ego.limits.a_min;
  if (!run.reveal_s) result.st.reset();  // never revealed: no "plan at the reveal"
  return result;
}

nlohmann::json ToJson(const CaseResult& r) {
  nlohmann::json j = {{"run", ToJson(r.run)}};
  if (!r.speed.empty()) j["speed"] = r.speed;
  if (r.st) j["st"] = ToJson(*r.st);
  return j;
}

CaseResult CaseResultFromJson(const nlohmann::json& j) {
  CaseResult r;
  r.run = ReportRunFromJson(j.at("run"));
  if (j.contains("speed")) r.speed = j.at("speed").get<std::vector<std::pair<double, double>>>();
  if (j.contains("st")) r.st = SnapshotFromJson(j.at("st"));
  return r;
}

}  // namespace ddp::twin
