// libFuzzer target for the scenario parser (twin::ParseScenario, FORMATS.md §3 and
// models/scenarios/README.md), with the project's models/ for the scene lookup.
//
// Input: the bytes are a scenario file. Oracles beyond "no crash, no sanitizer report":
//  - the parser either returns a scenario or throws InputError whose message starts with the
//    file label (nothing else escapes: an uncaught exception aborts, which libFuzzer reports);
//  - a returned scenario holds what scenario.h promises of its types: a scene file that
//    exists, duration > 0, an ego path of ≥ 2 finite points, speed ≥ 0, goal > 0, limits of
//    the right signs, agents with unique names, sizes > 0, ≥ 1 future each, probabilities in
//    [0, 1] summing to 1, every future starting at the agent's start, the truth in range;
//  - parsing is deterministic (the same text gives the same scenario).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <set>
#include <string>

#include "planner/core/problem_validation.h"
#include "twin/scenario/scenario.h"
#include "twin/io/yaml_fields.h"

namespace {

namespace tw = ddp::twin;

constexpr const char* kLabel = "fuzz.yaml";

void Check(bool ok) {
  if (!ok) __builtin_trap();
}

bool Finite(double x) { return std::isfinite(x); }

void CheckPath(const ddp::planner::Path& path) {
  Check(path.points().size() >= 2);
  for (const auto& p : path.points()) Check(Finite(p.x()) && Finite(p.y()));
  Check(Finite(path.length()) && path.length() > 0);
}

void CheckScenario(const tw::Scenario& s) {
  Check(std::filesystem::is_regular_file(s.scene_file));
  Check(Finite(s.duration) && s.duration > 0);
  CheckPath(s.ego.path);
  Check(Finite(s.ego.speed) && s.ego.speed >= 0);
  Check(Finite(s.ego.goal) && s.ego.goal > 0);
  const ddp::planner::Limits& l = s.ego.limits;
  Check(l.v_max > 0 && l.a_min < 0 && l.a_max > 0 && l.j_min < 0 && l.j_max > 0);
  for (double x : {l.v_max, l.a_min, l.a_max, l.j_min, l.j_max}) Check(Finite(x));
  std::set<std::string> names;
  for (const tw::ScenarioAgent& a : s.agents) {
    Check(names.insert(a.name).second);
    Check(Finite(a.length) && a.length > 0 && Finite(a.width) && a.width > 0);
    Check(!a.futures.empty());
    Check(a.truth >= 0 && static_cast<std::size_t>(a.truth) < a.futures.size());
    double sum = 0.0;
    for (const tw::AgentFuture& f : a.futures) {
      Check(f.probability >= 0 && f.probability <= 1);
      sum += f.probability;
      CheckPath(f.path);
      const auto& p0 = f.path.points().front();
      const auto& q0 = a.futures.front().path.points().front();
      Check((p0 - q0).norm() <= 1e-9);
      Check(!f.speed.knots().empty());
      for (const auto& k : f.speed.knots()) Check(Finite(k.v) && k.v >= 0);
      Check(a.FutureIndex(f.name) >= 0);
    }
    Check(std::abs(sum - 1.0) <= ddp::planner::kProbabilitySumTolerance);
  }
  Check(s.observation_noise.position >= 0 && s.observation_noise.heading >= 0);
}

const std::filesystem::path& ModelsDir() {
  static const std::filesystem::path dir = std::filesystem::path(DDPLAN_SOURCE_DIR) / "models";
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tw::Scenario s = tw::ParseScenario(text, kLabel, ModelsDir());
    CheckScenario(s);
    const tw::Scenario again = tw::ParseScenario(text, kLabel, ModelsDir());
    Check(again.name == s.name && again.duration == s.duration &&
          again.agents.size() == s.agents.size() && again.ego.goal == s.ego.goal &&
          again.TruthMap() == s.TruthMap());
  } catch (const tw::InputError& e) {
    const std::string what = e.what();
    Check(what.rfind(std::string(kLabel) + ":", 0) == 0);
  }
  return 0;
}
