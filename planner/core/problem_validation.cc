#include "planner/core/problem_validation.h"

#include <cmath>
#include <cstddef>
#include <sstream>
#include <utility>

#include "planner/core/escape_control.h"
#include "planner/core/input_limits.h"

namespace ddp::planner {

namespace {

// Shortest round-tripping text of a bound, for messages ("(0, 30]", "1e-06").
std::string Num(double x) {
  std::ostringstream os;
  os << x;
  return os.str();
}

void Fail(const std::string& field, const std::string& reason) {
  throw ValidationError(field, reason);
}

void Finite(double x, const std::string& field) {
  if (!std::isfinite(x)) Fail(field, "must be finite");
}

// lo < x ≤ hi (open below) or lo ≤ x ≤ hi; the message states the interval.
void InRange(double x, double lo, double hi, bool open_lo, const std::string& field) {
  Finite(x, field);
  const bool ok = (open_lo ? x > lo : x >= lo) && x <= hi;
  if (!ok)
    Fail(field, "must be in " + std::string(open_lo ? "(" : "[") + Num(lo) + ", " + Num(hi) + "]");
}

// lo ≤ x < hi (open above).
void InRangeOpenHi(double x, double lo, double hi, const std::string& field) {
  Finite(x, field);
  if (!(x >= lo && x < hi)) Fail(field, "must be in [" + Num(lo) + ", " + Num(hi) + ")");
}

void Magnitude(double x, const std::string& field) {
  Finite(x, field);
  if (std::abs(x) > kMaxMagnitude) Fail(field, "must be within ±" + Num(kMaxMagnitude));
}

std::string Index(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

void ValidateObstacle(const StObstacle& o, const std::string& path) {
  const std::string sp = path + ".samples";
  if (o.samples.empty()) Fail(sp, "must not be empty");
  if (o.samples.size() > static_cast<std::size_t>(kMaxSamplesPerBand)) {
    Fail(sp, "has " + std::to_string(o.samples.size()) + " samples, at most " +
                 std::to_string(kMaxSamplesPerBand) + " (kMaxSamplesPerBand)");
  }
  for (std::size_t i = 0; i < o.samples.size(); ++i) {
    const BandSample& b = o.samples[i];
    const std::string ip = Index(sp, i);
    Magnitude(b.t, ip + ".t");
    Magnitude(b.s_lo, ip + ".s_lo");
    Magnitude(b.s_hi, ip + ".s_hi");
    if (b.s_lo > b.s_hi) Fail(ip + ".s_lo", "must be <= s_hi");
    if (i > 0 && !(b.t > o.samples[i - 1].t)) Fail(ip + ".t", "must be strictly increasing");
  }
}

}  // namespace

// Field and reason as a message shows them (control characters escaped: a JSON key or name may
// hold "\n", and a message is one line), so every way a field path is built is covered.
ValidationError::ValidationError(const std::string& field, const std::string& reason)
    : InputError(EscapeControl(field) + ": " + EscapeControl(reason)),
      field_(EscapeControl(field)),
      reason_(EscapeControl(reason)) {}

ValidationError ValidationError::Within(const std::string& prefix) const {
  return ValidationError(prefix.empty() ? field_ : prefix + "." + field_, reason_);
}

void ValidateLimits(const Limits& l) {
  InRange(l.v_max, 0.0, kMaxSpeed, true, "v_max");
  InRangeOpenHi(l.a_min, -kMaxAcceleration, 0.0, "a_min");
  InRange(l.a_max, 0.0, kMaxAcceleration, true, "a_max");
  InRangeOpenHi(l.j_min, -kMaxJerk, 0.0, "j_min");
  InRange(l.j_max, 0.0, kMaxJerk, true, "j_max");
}

void ValidateWeights(const Weights& w) {
  InRange(w.v_ref, 0.0, kMaxSpeed, false, "v_ref");
  InRange(w.w_v, 0.0, kMaxWeight, false, "w_v");
  InRange(w.w_a, 0.0, kMaxWeight, false, "w_a");
  // w_j > 0 keeps the QP strictly convex in the jerks; below 1e-6 it is conditioned badly
  InRange(w.w_j, kMinJerkWeight, kMaxWeight, false, "w_j");
  InRange(w.w_s, 0.0, kMaxWeight, false, "w_s");
}

void ValidateProblem(const PlanningProblem& p) {
  InRange(p.horizon.dt, kMinDt, kMaxDt, false, "dt");
  if (p.horizon.steps < 1 || p.horizon.steps > kMaxSteps) {
    Fail("steps", "must be in 1.." + std::to_string(kMaxSteps));
  }
  Magnitude(p.ego.s, "ego.s");
  InRange(p.ego.v, 0.0, kMaxInitialSpeed, false, "ego.v");
  InRange(p.ego.a, -kMaxInitialAccel, kMaxInitialAccel, false, "ego.a");
  try {
    ValidateLimits(p.limits);
  } catch (const ValidationError& e) {
    throw e.Within("limits");
  }
  try {
    ValidateWeights(p.weights);
  } catch (const ValidationError& e) {
    throw e.Within("weights");
  }
  if (!PlannerKindFromString(ToString(p.planner))) Fail("planner", "is not a planner");
  switch (p.decision.mode) {
    case DecisionConfig::Mode::kSearch:
      // infinity is the default ("the horizon"); NaN is not a time
      if (std::isnan(p.decision.reveal_time) || p.decision.reveal_time < 0) {
        Fail("decision.reveal_time", "must be >= 0");
      }
      break;
    case DecisionConfig::Mode::kFixed:
      InRange(p.decision.t_d, 0.0, kMaxMagnitude, false, "decision.t_d");
      break;
    default:
      Fail("decision.mode", "must be search or fixed");
  }
  if (p.futures.empty()) Fail("futures", "must be a non-empty array");
  if (p.futures.size() > static_cast<std::size_t>(kMaxFutures)) {
    Fail("futures", "has " + std::to_string(p.futures.size()) + " futures, at most " +
                        std::to_string(kMaxFutures) + " (kMaxFutures)");
  }
  const long long size = static_cast<long long>(p.futures.size()) * p.horizon.steps;
  if (size > kMaxFutureSteps) {
    Fail("futures", "has " + std::to_string(p.futures.size()) + " futures of " +
                        std::to_string(p.horizon.steps) + " steps, futures × steps at most " +
                        std::to_string(kMaxFutureSteps) + " (kMaxFutureSteps)");
  }
  double total = 0.0;
  std::size_t obstacles = 0;
  for (std::size_t i = 0; i < p.futures.size(); ++i) {
    const Future& f = p.futures[i];
    const std::string fp = Index("futures", i);
    InRange(f.probability, 0.0, 1.0, false, fp + ".probability");
    total += f.probability;
    if (f.obstacles.size() > static_cast<std::size_t>(kMaxObstaclesPerFuture)) {
      Fail(fp + ".obstacles", "has " + std::to_string(f.obstacles.size()) + " obstacles, at most " +
                                  std::to_string(kMaxObstaclesPerFuture) +
                                  " (kMaxObstaclesPerFuture)");
    }
    obstacles += f.obstacles.size();
    if (obstacles > static_cast<std::size_t>(kMaxObstaclesTotal)) {
      Fail(fp + ".obstacles", "brings the obstacles of all futures to " +
                                  std::to_string(obstacles) + ", at most " +
                                  std::to_string(kMaxObstaclesTotal) + " (kMaxObstaclesTotal)");
    }
    for (std::size_t j = 0; j < f.obstacles.size(); ++j) {
      ValidateObstacle(f.obstacles[j], Index(fp + ".obstacles", j));
    }
  }
  if (std::abs(total - 1.0) > kProbabilitySumTolerance) {
    Fail("futures", "probabilities sum to " + std::to_string(total) + ", must sum to 1 within " +
                        Num(kProbabilitySumTolerance));
  }
}

}  // namespace ddp::planner
