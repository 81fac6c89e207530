#include "planner/io/problem_json.h"

#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <initializer_list>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "planner/core/input_limits.h"

namespace ddp::planner {

namespace {

using nlohmann::json;

std::string At(const std::string& path, const std::string& key) {
  // an empty key is shown as "" so that a field path is never empty (a message names it)
  const std::string shown = key.empty() ? std::string("\"\"") : key;
  return path.empty() ? shown : path + "." + shown;
}
std::string At(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

// Every key of an object must be one the format knows: a misspelt "probabilty" would
// otherwise be dropped silently (and the future's probability reported missing, or worse, an
// optional "weigths" block ignored). As strict as the twin's YAML.
void OnlyKeys(const json& obj, const std::string& path,
              std::initializer_list<std::string_view> known) {
  for (const auto& [key, value] : obj.items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string list;
    for (const std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
    throw ProblemError(At(path, key), "unknown key (expected one of " + list + ")");
  }
}

const json& Require(const json& obj, const std::string& path, const std::string& key) {
  if (!obj.contains(key)) throw ProblemError(At(path, key), "missing");
  return obj.at(key);
}

// Types only: ranges are ValidateProblem's (JSON cannot hold NaN or infinity, and a number
// that overflows a double does not parse).
double Number(const json& v, const std::string& field) {
  if (!v.is_number()) throw ProblemError(field, "must be a number");
  return v.get<double>();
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

// An array too long to validate element by element is rejected before it is converted.
void AtMost(const json& array, int limit, const std::string& field, const char* what,
            const char* name) {
  if (array.size() > static_cast<size_t>(limit)) {
    throw ProblemError(field, "has " + std::to_string(array.size()) + " " + what + ", at most " +
                                  std::to_string(limit) + " (" + name + ")");
  }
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
    OnlyKeys(o, path, {"agent", "samples"});
    const json& samples = o.at("samples");
    const std::string sp = At(path, "samples");
    if (!samples.is_array() || samples.empty()) {
      throw ProblemError(sp, "must be a non-empty array of [t, s_lo, s_hi]");
    }
    AtMost(samples, kMaxSamplesPerBand, sp, "samples", "kMaxSamplesPerBand");
    out.samples.reserve(samples.size());
    for (size_t i = 0; i < samples.size(); ++i) {
      const std::string ip = At(sp, i);
      const json& s = samples[i];
      if (!s.is_array() || s.size() != 3) throw ProblemError(ip, "must be [t, s_lo, s_hi]");
      out.samples.push_back(
          {Number(s[0], ip + "[0]"), Number(s[1], ip + "[1]"), Number(s[2], ip + "[2]")});
    }
    return out;
  }
  if (!rect) throw ProblemError(path, "needs t0, t1, s_lo, s_hi or samples");
  OnlyKeys(o, path, {"agent", "t0", "t1", "s_lo", "s_hi"});
  const double t0 = RequireNumber(o, path, "t0");
  const double t1 = RequireNumber(o, path, "t1");
  const double s_lo = RequireNumber(o, path, "s_lo");
  const double s_hi = RequireNumber(o, path, "s_hi");
  // the rectangle is a JSON form only (the library sees its two samples): its own check
  if (t0 > t1) throw ProblemError(At(path, "t1"), "must be >= t0");
  return StObstacle::Rectangle(out.agent, t0, t1, s_lo, s_hi);
}

// ValidateProblem names a band sample's members ("futures[1].obstacles[0].samples[1].t"):
// the document's path is "...samples[1][0]" for a band and "...t1" for a rectangle.
std::string DocumentPath(const json& doc, const std::string& field) {
  size_t i = 0, j = 0, k = 0;
  int used = 0;
  char member[8] = {};
  if (std::sscanf(field.c_str(), "futures[%zu].obstacles[%zu].samples[%zu].%7s%n", &i, &j, &k,
                  member, &used) != 4 ||
      static_cast<size_t>(used) != field.size()) {
    return field;
  }
  const std::string obstacle =
      "futures[" + std::to_string(i) + "].obstacles[" + std::to_string(j) + "]";
  const std::string m = member;
  const json& o = doc.at("futures").at(i).at("obstacles").at(j);
  if (o.contains("samples")) {
    const char* index = m == "t" ? "[0]" : m == "s_lo" ? "[1]" : "[2]";
    return obstacle + ".samples[" + std::to_string(k) + "]" + index;
  }
  if (m == "t") return obstacle + (k == 0 ? ".t0" : ".t1");
  return obstacle + "." + m;
}

// The parser callback that refuses a key given twice in one object (nlohmann keeps the last
// silently), naming its path: it follows the document as the parser reads it, one frame per
// open object or array.
class DuplicateKeyCheck {
 public:
  bool operator()(int /*depth*/, json::parse_event_t event, const json& parsed) {
    switch (event) {
      case json::parse_event_t::object_start:
      case json::parse_event_t::array_start:
        Count();
        frames_.push_back({event == json::parse_event_t::object_start, {}, {}, 0});
        break;
      case json::parse_event_t::object_end:
      case json::parse_event_t::array_end:
        if (!frames_.empty()) frames_.pop_back();
        break;
      case json::parse_event_t::key: {
        Frame& top = frames_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second) {
          throw ProblemError(At(Path(frames_.size() - 1), top.key), "key given twice");
        }
        break;
      }
      case json::parse_event_t::value:
        Count();
        break;
    }
    return true;
  }

 private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string key;  // the key being read (object)
    size_t next = 0;  // index of the next element (array)
  };

  // an element of an array: the array's next index
  void Count() {
    if (!frames_.empty() && !frames_.back().object) ++frames_.back().next;
  }

  // the path of the value frames_[n] stands for
  std::string Path(size_t n) const {
    std::string path;
    for (size_t i = 0; i < n; ++i) {
      path = frames_[i].object ? At(path, frames_[i].key) : At(path, frames_[i].next - 1);
    }
    return path;
  }

  std::vector<Frame> frames_;
};

PlanningProblem Convert(const json& doc) {
  if (!doc.is_object()) throw ProblemError("(document)", "must be a JSON object");
  OnlyKeys(doc, "", {"dt", "steps", "ego", "limits", "weights", "planner", "decision", "futures"});
  PlanningProblem p;
  p.horizon.dt = RequireNumber(doc, "", "dt");
  const json& steps = Require(doc, "", "steps");
  if (!steps.is_number_integer()) throw ProblemError("steps", "must be an integer");
  const long long n = steps.get<long long>();
  // before the cast to int; ValidateProblem states the same range
  if (n < 1 || n > kMaxSteps) {
    throw ProblemError("steps", "must be in 1.." + std::to_string(kMaxSteps));
  }
  p.horizon.steps = static_cast<int>(n);

  const json& ego = RequireObject(doc, "", "ego");
  OnlyKeys(ego, "ego", {"s", "v", "a"});
  p.ego.s = RequireNumber(ego, "ego", "s");
  p.ego.v = RequireNumber(ego, "ego", "v");
  p.ego.a = RequireNumber(ego, "ego", "a");

  const json& lim = RequireObject(doc, "", "limits");
  OnlyKeys(lim, "limits", {"v_max", "a_min", "a_max", "j_min", "j_max"});
  p.limits.v_max = RequireNumber(lim, "limits", "v_max");
  p.limits.a_min = RequireNumber(lim, "limits", "a_min");
  p.limits.a_max = RequireNumber(lim, "limits", "a_max");
  p.limits.j_min = RequireNumber(lim, "limits", "j_min");
  p.limits.j_max = RequireNumber(lim, "limits", "j_max");

  p.weights = DefaultWeights();
  if (doc.contains("weights")) {
    const json& w = RequireObject(doc, "", "weights");
    OnlyKeys(w, "weights", {"v_ref", "w_v", "w_a", "w_j", "w_s"});
    p.weights.v_ref = OptionalNumber(w, "weights", "v_ref", p.weights.v_ref);
    p.weights.w_v = OptionalNumber(w, "weights", "w_v", p.weights.w_v);
    p.weights.w_a = OptionalNumber(w, "weights", "w_a", p.weights.w_a);
    p.weights.w_j = OptionalNumber(w, "weights", "w_j", p.weights.w_j);
    p.weights.w_s = OptionalNumber(w, "weights", "w_s", p.weights.w_s);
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
      OnlyKeys(d, "decision", {"mode", "reveal_time"});  // a t_d would be ignored
      p.decision.mode = DecisionConfig::Mode::kSearch;
      p.decision.reveal_time = OptionalNumber(d, "decision", "reveal_time", p.decision.reveal_time);
    } else if (mode == "fixed") {
      OnlyKeys(d, "decision", {"mode", "t_d"});
      p.decision.mode = DecisionConfig::Mode::kFixed;
      p.decision.t_d = RequireNumber(d, "decision", "t_d");
    } else {
      throw ProblemError("decision.mode", "must be search or fixed");
    }
  }

  const json& futures = Require(doc, "", "futures");
  if (!futures.is_array() || futures.empty()) {
    throw ProblemError("futures", "must be a non-empty array");
  }
  AtMost(futures, kMaxFutures, "futures", "futures", "kMaxFutures");
  for (size_t i = 0; i < futures.size(); ++i) {
    const std::string fp = At("futures", i);
    const json& f = futures[i];
    if (!f.is_object()) throw ProblemError(fp, "must be an object");
    OnlyKeys(f, fp, {"name", "probability", "obstacles"});
    Future fut;
    const json& name = Require(f, fp, "name");
    if (!name.is_string()) throw ProblemError(At(fp, "name"), "must be a string");
    fut.name = name.get<std::string>();
    // the plan's branches are named by their futures: two of one name could not be told apart
    for (const Future& earlier : p.futures) {
      if (earlier.name == fut.name) {
        throw ProblemError(At(fp, "name"), "future '" + fut.name + "' is named twice");
      }
    }
    fut.probability = RequireNumber(f, fp, "probability");
    if (f.contains("obstacles")) {
      const json& obs = f.at("obstacles");
      const std::string op = At(fp, "obstacles");
      if (!obs.is_array()) throw ProblemError(op, "must be an array");
      AtMost(obs, kMaxObstaclesPerFuture, op, "obstacles", "kMaxObstaclesPerFuture");
      fut.obstacles.reserve(obs.size());
      for (size_t j = 0; j < obs.size(); ++j) {
        fut.obstacles.push_back(ObstacleFromJson(obs[j], At(op, j)));
      }
    }
    p.futures.push_back(std::move(fut));
  }
  return p;
}

}  // namespace

Weights DefaultWeights() { return Weights{}; }

PlanningProblem ProblemFromJson(const json& doc) {
  PlanningProblem p = Convert(doc);
  try {
    ValidateProblem(p);
  } catch (const ValidationError& e) {
    throw ProblemError(DocumentPath(doc, e.field()), e.reason());
  }
  return p;
}

void CheckProblemTextSize(std::string_view text) {
  if (text.size() > kMaxProblemBytes) {
    throw ProblemError("(document)", "more than " + std::to_string(kMaxProblemBytes) +
                                         " bytes (kMaxProblemBytes)");
  }
  // brackets outside strings; nlohmann's parser would recurse (and allocate) once per level
  int depth = 0;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        throw ProblemError("(document)", "nested more than " + std::to_string(kMaxJsonDepth) +
                                             " levels deep (kMaxJsonDepth)");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

PlanningProblem ParseProblem(std::string_view text) {
  CheckProblemTextSize(text);
  json doc;
  try {
    doc = json::parse(text, DuplicateKeyCheck());
  } catch (const json::exception& e) {
    // parse_error, and out_of_range for numbers that overflow a double (1e999)
    throw ProblemError("(document)", std::string("not valid JSON: ") + e.what());
  }
  return ProblemFromJson(doc);
}

}  // namespace ddp::planner
