#include "twin/scenario/scenario_limits.h"

#include <cmath>
#include <string>

#include "planner/core/problem_validation.h"
#include "twin/io/number_format.h"

namespace ddp::twin {
namespace {

namespace lim = scenario_limits;

// the messages' spelling of a number (twin/io/number_format.h), short in the checks below
std::string Fmt(double v) { return FormatGeneral(v, 10); }

// A range check: "must lie in [lo, hi] unit (scenario limit), got v".
void InRange(const Field& f, double v, double lo, double hi, const char* unit) {
  if (v >= lo && v <= hi) return;
  f.Fail("must lie in [" + Fmt(lo) + ", " + Fmt(hi) + "] " + unit + " (scenario limit), got " +
         Fmt(v));
}

void AtMost(const Field& f, double v, double hi, const char* unit) {
  if (v <= hi) return;
  f.Fail("must be at most " + Fmt(hi) + " " + unit + " (scenario limit), got " + Fmt(v));
}

void CountAtMost(const Field& f, std::size_t n, std::size_t max, const char* what) {
  if (n <= max) return;
  f.Fail(std::to_string(n) + " " + what + ", more than the scenario limit of " +
         std::to_string(max));
}

// Points of a path: their count and every coordinate.
void CheckPath(const planner::Path& path, const Field& f) {
  const auto& points = path.points();
  CountAtMost(f, points.size(), lim::kMaxPathPoints, "points");
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int c = 0; c < 2; ++c) {
      const double v = c == 0 ? points[i].x() : points[i].y();
      InRange(f.At(i).At(c), v, -lim::kMaxCoordinate, lim::kMaxCoordinate, "m");
    }
  }
}

// An agent's speed as written: a constant or knots [t, v].
void CheckSpeed(const Field& f) {
  if (f.IsScalar()) {
    InRange(f, f.Number(), 0.0, lim::kMaxAgentSpeed, "m/s");
    return;
  }
  CountAtMost(f, f.Size(), lim::kMaxSpeedKnots, "knots");
  for (std::size_t i = 0; i < f.Size(); ++i) {
    const Field k = f.At(i);
    InRange(k.At(0), k.At(0).Number(), -lim::kMaxKnotTime, lim::kMaxKnotTime, "s");
    InRange(k.At(1), k.At(1).Number(), 0.0, lim::kMaxAgentSpeed, "m/s");
  }
}

void CheckAgent(const ScenarioAgent& a, const Field& f) {
  const Field futures = f.Get("futures");
  const Field size = f.Get("size");
  InRange(size.At(0), a.length, lim::kMinAgentSize, lim::kMaxAgentSize, "m");
  InRange(size.At(1), a.width, lim::kMinAgentSize, lim::kMaxAgentSize, "m");
  for (std::size_t j = 0; j < a.futures.size(); ++j) {
    const Field future = futures.At(j);
    CheckPath(a.futures[j].path, future.Get("path"));
    CheckSpeed(future.Get("speed"));
  }
}

// The ego's limits and weights through the planner's own validation (`plan` rejects the same
// values with the same reason); its field ("w_j") becomes the scenario's ("ego.weights.w_j").
void CheckEgoParameters(const EgoTask& ego, const Field& f) {
  const auto check = [&f](const char* block, const auto& validate) {
    try {
      validate();
    } catch (const planner::ValidationError& e) {
      const std::optional<Field> given = f.Find(block);
      const std::optional<Field> value = given ? given->Find(e.field()) : std::nullopt;
      if (value) value->Fail(e.reason());
      // a default that is invalid cannot happen (planner::Limits and Weights are valid), but
      // the message must still name the place
      f.Fail(std::string(block) + "." + e.field() + ": " + e.reason());
    }
  };
  check("limits", [&ego] { planner::ValidateLimits(ego.limits); });
  check("weights", [&ego] { planner::ValidateWeights(ego.weights); });
}

}  // namespace

void CheckScenarioLimits(const Scenario& sc, const Field& root) {
  // counts first: what the run's time and memory grow with
  if (const std::optional<Field> agents = root.Find("agents")) {
    CountAtMost(*agents, sc.agents.size(), lim::kMaxAgents, "agents");
    for (std::size_t i = 0; i < sc.agents.size(); ++i) {
      CountAtMost(agents->At(i).Get("futures"), sc.agents[i].futures.size(),
                  lim::kMaxFuturesPerAgent, "futures");
    }
    // the product saturates past the limit: 8^64 would overflow any integer
    double joint = 1.0;
    for (const ScenarioAgent& a : sc.agents) joint *= static_cast<double>(a.futures.size());
    if (joint > static_cast<double>(lim::kMaxJointFutures)) {
      agents->Fail(Fmt(joint) + " joint futures (the product of the agents' future counts), " +
                   "more than the scenario limit of " + std::to_string(lim::kMaxJointFutures));
    }
    if (joint * static_cast<double>(sc.agents.size()) >
        static_cast<double>(lim::kMaxAgentJointFutures)) {
      agents->Fail(std::to_string(sc.agents.size()) + " agents × " + Fmt(joint) +
                   " joint futures, more than the scenario limit of " +
                   std::to_string(lim::kMaxAgentJointFutures) +
                   " (every cycle's problem must stay within the planner's obstacle limits)");
    }
  }
  AtMost(root.Get("duration"), sc.duration, lim::kMaxDuration, "s");

  const Field ego = root.Get("ego");
  CheckEgoParameters(sc.ego, ego);
  CheckPath(sc.ego.path, ego.Get("path"));
  InRange(ego.Get("speed"), sc.ego.speed, 0.0, lim::kMaxEgoSpeed, "m/s");
  const double length = sc.ego.path.length();
  if (sc.ego.goal > length) {
    ego.Get("goal").Fail("lies beyond the end of ego.path (" + Fmt(length) + " m), got " +
                         Fmt(sc.ego.goal) + ": the goal could never be reached");
  }

  if (const std::optional<Field> agents = root.Find("agents")) {
    for (std::size_t i = 0; i < sc.agents.size(); ++i) CheckAgent(sc.agents[i], agents->At(i));
  }
  if (const std::optional<Field> noise = root.Find("observation_noise")) {
    if (auto v = noise->Find("position")) {
      AtMost(*v, sc.observation_noise.position, lim::kMaxPositionNoise, "m");
    }
    if (auto v = noise->Find("heading")) {
      AtMost(*v, sc.observation_noise.heading, lim::kMaxHeadingNoise, "rad");
    }
  }
  if (const std::optional<Field> loc = root.Find("localisation")) {
    const LocalisationSettings& l = sc.localisation;
    if (auto v = loc->Find("rate_hz")) AtMost(*v, l.rate_hz, lim::kMaxLocalisationRate, "Hz");
    if (auto v = loc->Find("position_noise")) {
      AtMost(*v, l.position_noise, lim::kMaxPositionNoise, "m");
    }
    if (auto v = loc->Find("heading_noise")) {
      AtMost(*v, l.heading_noise, lim::kMaxHeadingNoise, "rad");
    }
    if (auto v = loc->Find("latency_s")) AtMost(*v, l.latency_s, lim::kMaxLocalisationLatency, "s");
  }
}

}  // namespace ddp::twin
