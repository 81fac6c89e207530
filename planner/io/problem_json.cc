#include "planner/io/problem_json.h"

#include <cmath>
#include <string>
#include <utility>

namespace ddp::planner {

namespace {

using nlohmann::json;

std::string At(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string At(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

const json& Require(const json& obj, const std::string& path, const std::string& key) {
  if (!obj.contains(key)) throw ProblemError(At(path, key), "missing");
  return obj.at(key);
}

// Beyond this magnitude no quantity of a 1/10-scale car means anything, and squares in the
// cost would overflow; rejecting it keeps every plan's cost finite.
constexpr double kMaxMagnitude = 1e12;

double Number(const json& v, const std::string& field) {
  if (!v.is_number()) throw ProblemError(field, "must be a number");
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw ProblemError(field, "must be finite");
  if (std::abs(x) > kMaxMagnitude) throw ProblemError(field, "must be within ±1e12");
  return x;
}

double RequireNumber(const json& obj, const std::string& path, const std::string& key) {
  return Number(Require(obj, path, key), At(path, key));
}

double OptionalNumber(const json& obj, const std::string& path, const std::string& key,
                      double fallback) {
  return obj.contains(key) ? Number(obj.at(key), At(path, key)) : fallback;
}

const json& RequireObject(const json& obj, const std::string& path, const std::string& key) {
  const json& v = Require(obj, path, key);
  if (!v.is_object()) throw ProblemError(At(path, key), "must be an object");
  return v;
}

std::string OptionalString(const json& obj, const std::string& path, const std::string& key,
                           const std::string& fallback) {
  if (!obj.contains(key)) return fallback;
  if (!obj.at(key).is_string()) throw ProblemError(At(path, key), "must be a string");
  return obj.at(key).get<std::string>();
}

void Positive(double x, const std::string& field) {
  if (!(x > 0)) throw ProblemError(field, "must be > 0");
}
void Negative(double x, const std::string& field) {
  if (!(x < 0)) throw ProblemError(field, "must be < 0");
}
void NonNegative(double x, const std::string& field) {
  if (!(x >= 0)) throw ProblemError(field, "must be >= 0");
}

StObstacle ObstacleFromJson(const json& o, const std::string& path) {
  if (!o.is_object()) throw ProblemError(path, "must be an object");
  StObstacle out;
  out.agent = OptionalString(o, path, "agent", "");
  const bool rect =
      o.contains("t0") || o.contains("t1") || o.contains("s_lo") || o.contains("s_hi");
  const bool band = o.contains("samples");
  if (rect && band) {
    throw ProblemError(path, "is either a rectangle {t0, t1, s_lo, s_hi} or a band {samples}");
  }
  if (band) {
    const json& samples = o.at("samples");
    const std::string sp = At(path, "samples");
    if (!samples.is_array() || samples.empty()) {
      throw ProblemError(sp, "must be a non-empty array of [t, s_lo, s_hi]");
    }
    for (size_t i = 0; i < samples.size(); ++i) {
      const std::string ip = At(sp, i);
      const json& s = samples[i];
      if (!s.is_array() || s.size() != 3) throw ProblemError(ip, "must be [t, s_lo, s_hi]");
      BandSample b{Number(s[0], ip + "[0]"), Number(s[1], ip + "[1]"), Number(s[2], ip + "[2]")};
      if (b.s_lo > b.s_hi) throw ProblemError(ip, "s_lo must be <= s_hi");
      if (!out.samples.empty() && b.t <= out.samples.back().t) {
        throw ProblemError(ip, "t must be strictly increasing");
      }
      out.samples.push_back(b);
    }
    return out;
  }
  if (!rect) throw ProblemError(path, "needs t0, t1, s_lo, s_hi or samples");
  const double t0 = RequireNumber(o, path, "t0");
  const double t1 = RequireNumber(o, path, "t1");
  const double s_lo = RequireNumber(o, path, "s_lo");
  const double s_hi = RequireNumber(o, path, "s_hi");
  if (t0 > t1) throw ProblemError(At(path, "t1"), "must be >= t0");
  if (s_lo > s_hi) throw ProblemError(At(path, "s_lo"), "must be <= s_hi");
  return StObstacle::Rectangle(out.agent, t0, t1, s_lo, s_hi);
}

}  // namespace

Weights DefaultWeights() { return Weights{}; }

PlanningProblem ProblemFromJson(const json& doc) {
  if (!doc.is_object()) throw ProblemError("(document)", "must be a JSON object");
  PlanningProblem p;
  p.horizon.dt = RequireNumber(doc, "", "dt");
  Positive(p.horizon.dt, "dt");
  const json& steps = Require(doc, "", "steps");
  if (!steps.is_number_integer()) throw ProblemError("steps", "must be an integer");
  const long long n = steps.get<long long>();
  if (n < 1 || n > 1000) throw ProblemError("steps", "must be in 1..1000");
  p.horizon.steps = static_cast<int>(n);

  const json& ego = RequireObject(doc, "", "ego");
  p.ego.s = RequireNumber(ego, "ego", "s");
  p.ego.v = RequireNumber(ego, "ego", "v");
  p.ego.a = RequireNumber(ego, "ego", "a");
  NonNegative(p.ego.v, "ego.v");

  const json& lim = RequireObject(doc, "", "limits");
  p.limits.v_max = RequireNumber(lim, "limits", "v_max");
  p.limits.a_min = RequireNumber(lim, "limits", "a_min");
  p.limits.a_max = RequireNumber(lim, "limits", "a_max");
  p.limits.j_min = RequireNumber(lim, "limits", "j_min");
  p.limits.j_max = RequireNumber(lim, "limits", "j_max");
  Positive(p.limits.v_max, "limits.v_max");
  Negative(p.limits.a_min, "limits.a_min");
  Positive(p.limits.a_max, "limits.a_max");
  Negative(p.limits.j_min, "limits.j_min");
  Positive(p.limits.j_max, "limits.j_max");

  p.weights = DefaultWeights();
  if (doc.contains("weights")) {
    const json& w = RequireObject(doc, "", "weights");
    p.weights.v_ref = OptionalNumber(w, "weights", "v_ref", p.weights.v_ref);
    p.weights.w_v = OptionalNumber(w, "weights", "w_v", p.weights.w_v);
    p.weights.w_a = OptionalNumber(w, "weights", "w_a", p.weights.w_a);
    p.weights.w_j = OptionalNumber(w, "weights", "w_j", p.weights.w_j);
    p.weights.w_s = OptionalNumber(w, "weights", "w_s", p.weights.w_s);
    NonNegative(p.weights.v_ref, "weights.v_ref");
    NonNegative(p.weights.w_v, "weights.w_v");
    NonNegative(p.weights.w_a, "weights.w_a");
    Positive(p.weights.w_j, "weights.w_j");  // keeps the QP strictly convex in the jerks
    NonNegative(p.weights.w_s, "weights.w_s");
  }

  const std::string planner = OptionalString(doc, "", "planner", "multi");
  const std::optional<PlannerKind> kind = PlannerKindFromString(planner);
  if (!kind) throw ProblemError("planner", std::string("must be ") + kPlannerKindChoices);
  p.planner = *kind;

  if (doc.contains("decision")) {
    const json& d = RequireObject(doc, "", "decision");
    const json& mode = Require(d, "decision", "mode");
    if (!mode.is_string()) throw ProblemError("decision.mode", "must be a string");
    if (mode == "search") {
      p.decision.mode = DecisionConfig::Mode::kSearch;
      p.decision.reveal_time = OptionalNumber(d, "decision", "reveal_time", p.decision.reveal_time);
      NonNegative(p.decision.reveal_time, "decision.reveal_time");
    } else if (mode == "fixed") {
      p.decision.mode = DecisionConfig::Mode::kFixed;
      p.decision.t_d = RequireNumber(d, "decision", "t_d");
      NonNegative(p.decision.t_d, "decision.t_d");
    } else {
      throw ProblemError("decision.mode", "must be search or fixed");
    }
  }

  const json& futures = Require(doc, "", "futures");
  if (!futures.is_array() || futures.empty()) {
    throw ProblemError("futures", "must be a non-empty array");
  }
  double total = 0.0;
  for (size_t i = 0; i < futures.size(); ++i) {
    const std::string fp = At("futures", i);
    const json& f = futures[i];
    if (!f.is_object()) throw ProblemError(fp, "must be an object");
    Future fut;
    const json& name = Require(f, fp, "name");
    if (!name.is_string()) throw ProblemError(At(fp, "name"), "must be a string");
    fut.name = name.get<std::string>();
    fut.probability = RequireNumber(f, fp, "probability");
    if (fut.probability < 0 || fut.probability > 1) {
      throw ProblemError(At(fp, "probability"), "must be in [0, 1]");
    }
    total += fut.probability;
    if (f.contains("obstacles")) {
      const json& obs = f.at("obstacles");
      if (!obs.is_array()) throw ProblemError(At(fp, "obstacles"), "must be an array");
      for (size_t j = 0; j < obs.size(); ++j) {
        fut.obstacles.push_back(ObstacleFromJson(obs[j], At(At(fp, "obstacles"), j)));
      }
    }
    p.futures.push_back(std::move(fut));
  }
  if (std::abs(total - 1.0) > 1e-6) {
    throw ProblemError(
        "futures", "probabilities sum to " + std::to_string(total) + ", must sum to 1 within 1e-6");
  }
  return p;
}

PlanningProblem ParseProblem(const std::string& text) {
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for numbers that overflow a double (1e999)
    throw ProblemError("(document)", std::string("not valid JSON: ") + e.what());
  }
  return ProblemFromJson(doc);
}

}  // namespace ddp::planner
