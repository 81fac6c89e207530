#include "twin/scenario/scenario.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "planner/core/planning_problem.h"
#include "planner/core/problem_validation.h"
#include "planner/predict/prediction.h"
#include "twin/io/model_paths.h"
#include "twin/io/number_format.h"
#include "twin/io/safe_name.h"
#include "twin/io/yaml_fields.h"
#include "twin/scenario/prediction_settings.h"
#include "twin/scenario/scenario_limits.h"

namespace ddp::twin {
namespace {

namespace lim = scenario_limits;

constexpr double kSameStart = 1e-9;  // m: "paths of one agent share their start"

// the messages' spelling of a number (twin/io/number_format.h), short in the checks below
std::string Fmt(double v) { return FormatGeneral(v, 10); }

// The tolerance as the scenario README writes it: "1e-6", not printf's "1e-06".
std::string FmtTolerance(double v) {
  std::string s = Fmt(v);
  const size_t e = s.find("e-0");
  if (e != std::string::npos) s.erase(e + 2, 1);
  return s;
}

// A scenario limit (scenario_limits.h): "must lie in [lo, hi] unit (scenario limit), got v".
void InRange(const Field& f, double v, double lo, double hi, const char* unit) {
  if (v >= lo && v <= hi) return;
  f.Fail("must lie in [" + Fmt(lo) + ", " + Fmt(hi) + "] " + unit + " (scenario limit), got " +
         Fmt(v));
}

void AtMost(const Field& f, double v, double hi, const char* unit) {
  if (v <= hi) return;
  f.Fail("must be at most " + Fmt(hi) + " " + unit + " (scenario limit), got " + Fmt(v));
}

// Counts are checked before their elements are read: what the run's time and memory grow with.
void CountAtMost(const Field& f, std::size_t n, std::size_t max, const char* what) {
  if (n <= max) return;
  f.Fail(std::to_string(n) + " " + what + ", more than the scenario limit of " +
         std::to_string(max));
}

double AtLeast(const Field& f, double lo) {
  const double v = f.Number();
  if (!(v >= lo)) f.Fail("must be >= " + Fmt(lo) + ", got " + Fmt(v));
  return v;
}

// >= 0 and at most the scenario limit hi (a noise, a latency).
double NonNegativeAtMost(const Field& f, double hi, const char* unit) {
  const double v = AtLeast(f, 0.0);
  AtMost(f, v, hi, unit);
  return v;
}

double Positive(const Field& f) {
  const double v = f.Number();
  if (!(v > 0.0)) f.Fail("must be > 0, got " + Fmt(v));
  return v;
}

// A scenario, agent or future name: data that becomes file names and gnuplot text, so it is
// kept to the safe set (twin/io/safe_name.h): a shared file can neither run nor write anything.
std::string SafeName(const Field& f) {
  std::string s = f.String();
  if (s.empty()) f.Fail("must not be empty");
  if (!IsSafeName(s)) {
    const std::string got =
        s.size() <= kMaxNameLength ? "'" + s + "'" : std::to_string(s.size()) + " characters";
    f.Fail("must be " + std::string(kSafeNameRule) + ", got " + got);
  }
  return s;
}

planner::Point2 ParsePoint(const Field& f) {
  if (!f.IsSequence() || f.Size() != 2) f.Fail("expected a point [x, y]");
  return {f.At(0).Number(), f.At(1).Number()};
}

planner::Path ParsePath(const Field& f) {
  if (!f.IsSequence()) f.Fail("expected a list of points [[x, y], ...]");
  if (f.Size() < 2) f.Fail("needs at least two points");
  CountAtMost(f, f.Size(), lim::kMaxPathPoints, "points");
  std::vector<planner::Point2> points;
  for (size_t i = 0; i < f.Size(); ++i) points.push_back(ParsePoint(f.At(i)));
  for (size_t i = 1; i < points.size(); ++i) {
    if (points[i] == points[i - 1]) {
      f.At(i).Fail("repeats the previous point (the heading would be undefined)");
    }
  }
  for (size_t i = 0; i < points.size(); ++i) {
    for (int c = 0; c < 2; ++c) {
      InRange(f.At(i).At(c), points[i][c], -lim::kMaxCoordinate, lim::kMaxCoordinate, "m");
    }
  }
  try {
    return planner::Path(std::move(points));
  } catch (const std::invalid_argument& e) {
    f.Fail(e.what());
  }
}

// An agent's speed (m/s), scalar or knot: >= 0 and within the scenario limit.
double AgentSpeed(const Field& f) {
  const double v = AtLeast(f, 0.0);
  InRange(f, v, 0.0, lim::kMaxAgentSpeed, "m/s");
  return v;
}

planner::SpeedProfile ParseSpeed(const Field& f) {
  if (f.IsScalar()) return planner::SpeedProfile::Constant(AgentSpeed(f));
  if (!f.IsSequence() || f.Size() == 0) {
    f.Fail("expected a speed (m/s) or a list of [t, v] knots");
  }
  CountAtMost(f, f.Size(), lim::kMaxSpeedKnots, "knots");
  std::vector<planner::SpeedKnot> knots;
  for (size_t i = 0; i < f.Size(); ++i) {
    const Field k = f.At(i);
    if (!k.IsSequence() || k.Size() != 2) k.Fail("expected a knot [t, v]");
    const double t = k.At(0).Number();
    if (i > 0 && !(t > knots.back().t)) k.At(0).Fail("times must be strictly increasing");
    InRange(k.At(0), t, -lim::kMaxKnotTime, lim::kMaxKnotTime, "s");
    knots.push_back({t, AgentSpeed(k.At(1))});
  }
  return planner::SpeedProfile::Piecewise(std::move(knots));
}

planner::Limits ParseLimits(const std::optional<Field>& f) {
  planner::Limits l;
  if (!f) return l;
  f->CheckKeys({"v_max", "a_min", "a_max", "j_min", "j_max"});
  // ranges: planner::ValidateLimits, the one validation `plan` uses too (ParseEgo)
  if (auto v = f->Find("v_max")) l.v_max = v->Number();
  if (auto v = f->Find("a_max")) l.a_max = v->Number();
  if (auto v = f->Find("j_max")) l.j_max = v->Number();
  if (auto v = f->Find("a_min")) l.a_min = v->Number();
  if (auto v = f->Find("j_min")) l.j_min = v->Number();
  return l;
}

planner::Weights ParseWeights(const std::optional<Field>& f) {
  planner::Weights w;
  if (!f) return w;
  f->CheckKeys({"v_ref", "w_v", "w_a", "w_j", "w_s"});
  // ranges: planner::ValidateWeights (ParseEgo)
  if (auto v = f->Find("v_ref")) w.v_ref = v->Number();
  if (auto v = f->Find("w_v")) w.w_v = v->Number();
  if (auto v = f->Find("w_a")) w.w_a = v->Number();
  if (auto v = f->Find("w_j")) w.w_j = v->Number();
  if (auto v = f->Find("w_s")) w.w_s = v->Number();
  return w;
}

// The ego's limits and weights through the planner's own validation (`plan` rejects the same
// values with the same reason); its field ("w_j") becomes the scenario's ("ego.weights.w_j").
template <typename Validate>
void CheckEgoBlock(const Field& ego, const char* block, const Validate& validate) {
  try {
    validate();
  } catch (const planner::ValidationError& e) {
    const std::optional<Field> given = ego.Find(block);
    const std::optional<Field> value = given ? given->Find(e.field()) : std::nullopt;
    if (value) value->Fail(e.reason());
    // a default that is invalid cannot happen (planner::Limits and Weights are valid), but
    // the message must still name the place
    ego.Fail(std::string(block) + "." + e.field() + ": " + e.reason());
  }
}

EgoTask ParseEgo(const Field& f) {
  f.CheckKeys({"path", "speed", "goal", "limits", "weights"});
  planner::Path path = ParsePath(f.Get("path"));
  const Field speed_field = f.Get("speed");
  const double speed = AtLeast(speed_field, 0.0);
  InRange(speed_field, speed, 0.0, lim::kMaxEgoSpeed, "m/s");
  const Field goal_field = f.Get("goal");
  const double goal = Positive(goal_field);
  const double length = path.length();
  if (goal > length) {
    goal_field.Fail("lies beyond the end of ego.path (" + Fmt(length) + " m), got " + Fmt(goal) +
                    ": the goal could never be reached");
  }
  const planner::Limits limits = ParseLimits(f.Find("limits"));
  CheckEgoBlock(f, "limits", [&limits] { planner::ValidateLimits(limits); });
  const planner::Weights weights = ParseWeights(f.Find("weights"));
  CheckEgoBlock(f, "weights", [&weights] { planner::ValidateWeights(weights); });
  return EgoTask{std::move(path), speed, goal, limits, weights};
}

AgentFuture ParseFuture(const Field& f, bool only_future) {
  f.CheckKeys({"name", "probability", "path", "speed"});
  std::string name = SafeName(f.Get("name"));
  double p = 1.0;
  // a lone future is certain; with several, each must say how likely it is
  const std::optional<Field> pf = only_future ? f.Find("probability") : f.Get("probability");
  if (pf) {
    p = pf->Number();
    if (!(p >= 0.0 && p <= 1.0)) pf->Fail("must lie in [0, 1], got " + Fmt(p));
  }
  return AgentFuture{std::move(name), p, ParsePath(f.Get("path")), ParseSpeed(f.Get("speed"))};
}

ScenarioAgent ParseAgent(const Field& f) {
  f.CheckKeys({"name", "type", "size", "futures", "truth", "margin"});
  ScenarioAgent a;
  a.name = SafeName(f.Get("name"));
  const Field type = f.Get("type");
  const std::optional<AgentKind> kind = ParseKind(type.String());
  if (!kind) type.Fail("must be pedestrian or car, got '" + type.String() + "'");
  a.kind = *kind;
  const Field size = f.Get("size");
  if (!size.IsSequence() || size.Size() != 2) size.Fail("expected [length, width] (m)");
  a.length = Positive(size.At(0));
  InRange(size.At(0), a.length, lim::kMinAgentSize, lim::kMaxAgentSize, "m");
  a.width = Positive(size.At(1));
  InRange(size.At(1), a.width, lim::kMinAgentSize, lim::kMaxAgentSize, "m");
  const std::optional<Field> margin = f.Find("margin");
  a.margin = margin ? NonNegativeAtMost(*margin, lim::kMaxMargin, "m") : DefaultMargin(a.kind);

  const Field futures = f.Get("futures");
  if (!futures.IsSequence() || futures.Size() == 0) futures.Fail("needs at least one future");
  CountAtMost(futures, futures.Size(), lim::kMaxFuturesPerAgent, "futures");
  const bool only = futures.Size() == 1;
  double sum = 0.0;
  for (size_t j = 0; j < futures.Size(); ++j) {
    AgentFuture future = ParseFuture(futures.At(j), only);
    if (a.FutureIndex(future.name) >= 0) {
      futures.At(j).Get("name").Fail("future '" + future.name + "' is named twice");
    }
    if (future.name == planner::AgentBelief::kCatchAll) {
      futures.At(j).Get("name").Fail("'" + future.name +
                                     "' is the name of the stack's catch-all future");
    }
    const planner::Point2 start = future.path.points().front();
    if (j > 0 && (start - a.futures.front().path.points().front()).norm() > kSameStart) {
      const planner::Point2 s0 = a.futures.front().path.points().front();
      futures.At(j).Get("path").At(0).Fail("does not start where " + futures.At(0).path() +
                                           ".path starts (" + Fmt(s0.x()) + ", " + Fmt(s0.y()) +
                                           "): an agent's paths share their start");
    }
    sum += future.probability;
    a.futures.push_back(std::move(future));
  }
  if (std::abs(sum - 1.0) > planner::kProbabilitySumTolerance) {
    futures.Fail("probabilities sum to " + Fmt(sum) + ", not 1 (within " +
                 FmtTolerance(planner::kProbabilitySumTolerance) + ")");
  }

  if (const std::optional<Field> truth = only ? f.Find("truth") : f.Get("truth")) {
    const std::string name = truth->String();
    a.truth = a.FutureIndex(name);
    if (a.truth < 0) {
      std::string known;
      for (const auto& fu : a.futures) known += (known.empty() ? "" : ", ") + fu.name;
      truth->Fail("'" + name + "' names no future of agent '" + a.name + "' (" + known + ")");
    }
  }
  return a;
}

ObservationNoise ParseNoise(const std::optional<Field>& f) {
  ObservationNoise n;
  if (!f) return n;
  f->CheckKeys({"position", "heading"});
  if (auto v = f->Find("position")) n.position = NonNegativeAtMost(*v, lim::kMaxPositionNoise, "m");
  if (auto v = f->Find("heading")) n.heading = NonNegativeAtMost(*v, lim::kMaxHeadingNoise, "rad");
  return n;
}

LocalisationSettings ParseLocalisation(const std::optional<Field>& f) {
  LocalisationSettings l;
  if (!f) return l;
  f->CheckKeys({"perfect", "rate_hz", "position_noise", "heading_noise", "latency_s"});
  if (auto v = f->Find("perfect")) l.perfect = v->Bool();
  if (auto v = f->Find("rate_hz")) {
    l.rate_hz = Positive(*v);
    AtMost(*v, l.rate_hz, lim::kMaxLocalisationRate, "Hz");
  }
  if (auto v = f->Find("position_noise")) {
    l.position_noise = NonNegativeAtMost(*v, lim::kMaxPositionNoise, "m");
  }
  if (auto v = f->Find("heading_noise")) {
    l.heading_noise = NonNegativeAtMost(*v, lim::kMaxHeadingNoise, "rad");
  }
  if (auto v = f->Find("latency_s")) {
    l.latency_s = NonNegativeAtMost(*v, lim::kMaxLocalisationLatency, "s");
  }
  return l;
}

TimeToGoalVs ParseTimeToGoalVs(const Field& f) {
  f.CheckKeys({"planner", "at_most_ratio"});
  TimeToGoalVs vs;
  const Field p = f.Get("planner");
  vs.planner = p.String();
  if (!planner::PlannerKindFromString(vs.planner)) {
    p.Fail("must be multi, most_likely or conservative, got '" + vs.planner + "'");
  }
  vs.at_most_ratio = Positive(f.Get("at_most_ratio"));
  return vs;
}

// perturbation: {latency: S, speed: K, shift: S, noise: K}, at least one; the ranges of
// `twin report`'s levels
RunPerturbation ParsePerturbation(const Field& f) {
  if (!f.IsMap()) f.Fail("expected a mapping of latency, speed, shift and noise");
  f.CheckKeys({"latency", "speed", "shift", "noise"});
  RunPerturbation p;
  if (auto v = f.Find("latency")) {
    p.latency_s = v->Number();
    InRange(*v, *p.latency_s, 0.0, 1.0, "s");
  }
  if (auto v = f.Find("speed")) p.speed_scale = Positive(*v);
  if (auto v = f.Find("shift")) p.shift_s = v->Number();
  if (auto v = f.Find("noise")) p.noise_scale = AtLeast(*v, 0.0);
  if (!p.Any()) f.Fail("perturbs nothing: give latency, speed, shift or noise");
  return p;
}

// The checks of an expectation (everything but which runs it applies to); true if any.
bool ParseChecks(const Field& f, Expectation* e) {
  if (auto v = f.Find("collided")) e->collided = v->Bool();
  if (auto v = f.Find("at_fault_collided")) e->at_fault_collided = v->Bool();
  if (auto v = f.Find("min_time_to_collision_s")) e->min_time_to_collision_s = AtLeast(*v, 0.0);
  if (auto v = f.Find("reached_goal")) e->reached_goal = v->Bool();
  if (auto v = f.Find("min_clearance_m")) e->min_clearance_m = AtLeast(*v, 0.0);
  if (auto v = f.Find("max_time_to_goal_s")) e->max_time_to_goal_s = Positive(*v);
  if (auto v = f.Find("min_speed_at_least_mps")) e->min_speed_at_least_mps = AtLeast(*v, 0.0);
  if (auto v = f.Find("stopped")) e->stopped = v->Bool();
  if (auto v = f.Find("max_brake_decel_at_most_mps2")) {
    e->max_brake_decel_at_most_mps2 = AtLeast(*v, 0.0);
  }
  if (auto v = f.Find("max_brake_decel_at_least_mps2")) {
    e->max_brake_decel_at_least_mps2 = AtLeast(*v, 0.0);
  }
  if (auto v = f.Find("time_to_goal_vs")) {
    if (!v->IsMap()) v->Fail("expected {planner: P, at_most_ratio: R}");
    e->time_to_goal_vs = ParseTimeToGoalVs(*v);
  }
  if (auto list = f.Find("any_of")) {
    if (!list->IsSequence() || list->Size() == 0) list->Fail("expected a non-empty list of checks");
    for (size_t i = 0; i < list->Size(); ++i) {
      const Field item = list->At(i);
      if (!item.IsMap()) item.Fail("expected a mapping of checks");
      item.CheckKeys({"collided", "at_fault_collided", "min_time_to_collision_s", "reached_goal",
                      "min_clearance_m", "max_time_to_goal_s", "min_speed_at_least_mps", "stopped",
                      "max_brake_decel_at_most_mps2", "max_brake_decel_at_least_mps2",
                      "time_to_goal_vs", "any_of"});
      for (const char* scope : {"planner", "truth", "perturbation"}) {
        if (item.Find(scope)) item.Get(scope).Fail("belongs to the expectation, not to any_of");
      }
      Expectation sub;
      if (!ParseChecks(item, &sub)) item.Fail("checks nothing");
      e->any_of.push_back(std::move(sub));
    }
  }
  return e->collided || e->at_fault_collided || e->min_time_to_collision_s || e->reached_goal ||
         e->min_clearance_m || e->max_time_to_goal_s || e->min_speed_at_least_mps || e->stopped ||
         e->max_brake_decel_at_most_mps2 || e->max_brake_decel_at_least_mps2 ||
         e->time_to_goal_vs || !e->any_of.empty();
}

Expectation ParseExpectation(const Field& f, const std::vector<ScenarioAgent>& agents) {
  f.CheckKeys({"planner", "truth", "perturbation", "collided", "at_fault_collided",
               "min_time_to_collision_s", "reached_goal", "min_clearance_m", "max_time_to_goal_s",
               "min_speed_at_least_mps", "stopped", "max_brake_decel_at_most_mps2",
               "max_brake_decel_at_least_mps2", "time_to_goal_vs", "any_of"});
  Expectation e;
  if (auto p = f.Find("planner")) {
    const std::string name = p->String();
    if (name != "any" && !planner::PlannerKindFromString(name)) {
      p->Fail("must be multi, most_likely, conservative or any, got '" + name + "'");
    }
    if (name != "any") e.planner = name;
  }
  if (auto t = f.Find("truth")) {
    if (t->IsScalar()) {
      if (t->String() != "any") t->Fail("expected any or a mapping agent: future");
    } else {
      if (!t->IsMap()) t->Fail("expected any or a mapping agent: future");
      std::map<std::string, std::string> truth;
      for (const auto& kv : t->node()) {
        // a list or mapping as the key ({[a, b]: x}) names no agent (and as<string> would throw)
        if (!kv.first.IsScalar()) t->Fail("keys must be agent names (plain text)");
        const std::string agent = kv.first.Scalar();
        const std::optional<Field> value = t->Find(agent);
        if (!value) t->Fail("agent '" + agent + "' needs a future");
        const std::string future = value->String();
        const ScenarioAgent* match = nullptr;
        for (const auto& a : agents) {
          if (a.name == agent) match = &a;
        }
        if (match == nullptr) value->Fail("names no agent of the scenario");
        if (match->FutureIndex(future) < 0) {
          value->Fail("'" + future + "' names no future of agent '" + agent + "'");
        }
        truth[agent] = future;
      }
      e.truth = std::move(truth);
    }
  }
  if (auto p = f.Find("perturbation")) e.perturbation = ParsePerturbation(*p);
  if (!ParseChecks(f, &e)) {
    f.Fail(
        "checks nothing: give collided, at_fault_collided, min_time_to_collision_s, "
        "reached_goal, min_clearance_m, max_time_to_goal_s, min_speed_at_least_mps, stopped, "
        "max_brake_decel_at_most_mps2, max_brake_decel_at_least_mps2, time_to_goal_vs or any_of");
  }
  if (e.time_to_goal_vs && e.planner && *e.planner == e.time_to_goal_vs->planner) {
    f.Get("time_to_goal_vs").Get("planner").Fail("compares the planner with itself");
  }
  return e;
}

// The joint futures (the product of the agents' future counts) and agents × joint futures: what
// the planner's work per cycle grows with (scenario_limits.h).
void CheckJointFutures(const Field& list, const std::vector<ScenarioAgent>& agents) {
  // the product saturates past the limit: 8^64 would overflow any integer
  double joint = 1.0;
  for (const ScenarioAgent& a : agents) joint *= static_cast<double>(a.futures.size());
  if (joint > static_cast<double>(lim::kMaxJointFutures)) {
    list.Fail(Fmt(joint) + " joint futures (the product of the agents' future counts), " +
              "more than the scenario limit of " + std::to_string(lim::kMaxJointFutures));
  }
  if (joint * static_cast<double>(agents.size()) >
      static_cast<double>(lim::kMaxAgentJointFutures)) {
    list.Fail(std::to_string(agents.size()) + " agents × " + Fmt(joint) +
              " joint futures, more than the scenario limit of " +
              std::to_string(lim::kMaxAgentJointFutures) +
              " (every cycle's problem must stay within the planner's obstacle limits)");
  }
}

}  // namespace

int ScenarioAgent::FutureIndex(const std::string& future) const {
  for (size_t j = 0; j < futures.size(); ++j) {
    if (futures[j].name == future) return static_cast<int>(j);
  }
  return -1;
}

std::string RunPerturbation::Describe() const {
  std::string d;
  const auto add = [&d](const std::string& part) { d += (d.empty() ? "" : ", ") + part; };
  if (latency_s) add("latency " + Fmt(*latency_s) + " s");
  if (speed_scale) add("speed x" + Fmt(*speed_scale));
  if (shift_s) add("shift " + Fmt(*shift_s) + " s");
  if (noise_scale) add("noise x" + Fmt(*noise_scale));
  return d.empty() ? "none" : d;
}

bool Expectation::AppliesTo(const std::string& run_planner,
                            const std::map<std::string, std::string>& run_truth) const {
  if (planner && *planner != run_planner) return false;
  if (!truth) return true;
  for (const auto& [agent, future] : *truth) {
    const auto it = run_truth.find(agent);
    if (it == run_truth.end() || it->second != future) return false;
  }
  return true;
}

std::map<std::string, std::string> Scenario::TruthMap() const {
  std::map<std::string, std::string> m;
  for (const auto& a : agents) m[a.name] = a.Truth().name;
  return m;
}

std::vector<AgentBody> Scenario::Bodies() const {
  std::vector<AgentBody> bodies;
  for (const auto& a : agents) bodies.push_back(a.Body());
  return bodies;
}

Scenario ParseScenario(const std::string& text, const std::string& file_label,
                       const std::filesystem::path& models_dir) {
  const Field root = Field::Parse(text, file_label);
  if (!root.IsMap()) root.Fail("expected a mapping of keys to values at the top level");
  root.CheckKeys({"name", "description", "scene", "duration", "ego", "agents", "expectations",
                  "observation_noise", "seed", "localisation", "prediction"});
  std::string name = SafeName(root.Get("name"));
  std::string description;
  if (auto d = root.Find("description")) description = d->String();
  const Field scene = root.Get("scene");
  std::filesystem::path scene_file;
  try {
    scene_file = ScenePath(models_dir, scene.String());
  } catch (const std::invalid_argument& e) {
    scene.Fail(e.what());
  }
  const Field duration_field = root.Get("duration");
  const double duration = Positive(duration_field);
  AtMost(duration_field, duration, lim::kMaxDuration, "s");
  EgoTask ego = ParseEgo(root.Get("ego"));

  std::vector<ScenarioAgent> agents;
  if (auto list = root.Find("agents")) {
    if (!list->IsSequence()) list->Fail("expected a list of agents");
    CountAtMost(*list, list->Size(), lim::kMaxAgents, "agents");
    for (size_t i = 0; i < list->Size(); ++i) {
      ScenarioAgent a = ParseAgent(list->At(i));
      for (const auto& other : agents) {
        if (other.name == a.name)
          list->At(i).Get("name").Fail("agent '" + a.name + "' is named twice");
      }
      agents.push_back(std::move(a));
    }
    CheckJointFutures(*list, agents);
  }

  std::vector<Expectation> expectations;
  if (auto list = root.Find("expectations")) {
    if (!list->IsSequence()) list->Fail("expected a list of expectations");
    for (size_t i = 0; i < list->Size(); ++i) {
      expectations.push_back(ParseExpectation(list->At(i), agents));
    }
  }
  std::optional<std::uint64_t> seed;
  if (auto s = root.Find("seed")) {
    const std::int64_t v = s->Integer();
    if (v < 0) s->Fail("must be >= 0");
    seed = static_cast<std::uint64_t>(v);
  }
  Scenario sc{std::move(name),
              std::move(description),
              scene.String(),
              std::move(scene_file),
              duration,
              std::move(ego),
              std::move(agents),
              ParseNoise(root.Find("observation_noise")),
              ParseLocalisation(root.Find("localisation")),
              seed,
              std::move(expectations),
              std::filesystem::path()};
  sc.prediction = ParsePrediction(root.Find("prediction"));
  return sc;
}

Scenario LoadScenario(const std::filesystem::path& file, const std::filesystem::path& models_dir) {
  Scenario s = ParseScenario(ReadTextFile(file, kMaxYamlBytes), file.string(), models_dir);
  s.source = file;
  return s;
}

double DefaultMargin(AgentKind kind) {
  // models/scenarios/README.md, "Margins": sensing (ego and agent, 95 %) plus the agent's
  // own freedom (a pedestrian sidesteps and swings its arms; a car's box is its body)
  return kind == AgentKind::kPedestrian ? 0.15 : 0.10;
}

void OverrideMargins(Scenario& scenario, double margin) {
  if (!(margin >= 0.0 && margin <= lim::kMaxMargin)) {  // NaN fails both
    throw std::invalid_argument("margin must lie in [0, " + Fmt(lim::kMaxMargin) + "] m");
  }
  for (auto& a : scenario.agents) a.margin = margin;
}

void OverrideTruth(Scenario& scenario, const std::string& agent, const std::string& future) {
  for (auto& a : scenario.agents) {
    if (a.name != agent) continue;
    const int j = a.FutureIndex(future);
    if (j < 0) {
      throw InputError("agent '" + agent + "' has no future '" + future + "'");
    }
    a.truth = j;
    return;
  }
  throw InputError("scenario '" + scenario.name + "' has no agent '" + agent + "'");
}

}  // namespace ddp::twin
