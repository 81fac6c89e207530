#include "twin/sweep/run_id.h"

#include <cstdio>

#include "twin/io/fnv_hash.h"
#include "twin/io/yaml_fields.h"

namespace ddp::twin {

namespace {

// every digit a double has (%.17g round-trips), so two levels never share an id
std::string Exact(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// the largest file hashed: a scenario's limit, and a generous one for its scene
constexpr std::uintmax_t kMaxHashedBytes = 64U << 20U;

}  // namespace

std::string ScenarioContentHash(const Scenario& sc) {
  std::uint64_t h = Fnv1a64(ReadTextFile(sc.source, kMaxYamlBytes));
  h = Fnv1a64(std::string_view("\0", 1), h);
  h = Fnv1a64(ReadTextFile(sc.scene_file, kMaxHashedBytes), h);
  for (const ScenarioAgent& a : sc.agents) h = Fnv1a64("\n" + a.name + "=" + Exact(a.margin), h);
  return HexId(h);
}

std::string RunId(const RunIdFields& f) {
  const std::string text = "ddplan run id 1\nscenario=" + f.scenario_hash + "\ntruth=" + f.truth +
                           "\nplanner=" + f.planner +
                           "\nseed_index=" + std::to_string(f.seed_index) +
                           "\nperturbation=" + f.perturbation + "\nlevel=" + Exact(f.level) + "\n";
  return HexId(Fnv1a64(text));
}

std::string PerturbationText(const RunPerturbation& p) {
  if (!p.Any()) return "none";
  std::string s;
  const auto add = [&s](const char* name, const std::optional<double>& v) {
    if (v) s += (s.empty() ? "" : ";") + std::string(name) + "=" + Exact(*v);
  };
  add("latency", p.latency_s);
  add("speed", p.speed_scale);
  add("shift", p.shift_s);
  add("noise", p.noise_scale);
  return s;
}

}  // namespace ddp::twin
