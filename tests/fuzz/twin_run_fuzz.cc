// libFuzzer target for the whole `twin run` path (issue #18): a mutated scenario and a mutated
// car file, and, when both load, a short episode with the planner in the loop over the memory
// bridge (the emulated VESC), no outputs.
//
// Input: a scenario YAML, the line kCarSeparator, then a car YAML (models/car.yaml's format);
// without the separator the shipped car. Seeds: every models/scenarios/*.yaml with the shipped
// car.yaml (tests/fuzz/corpus/twin_run). The run is cut to kMaxSimSeconds of simulated time.
// Oracle: the run ends only as documented (README "Scenario limits and the physics guard"):
//  - an InputError before the run (scenario or car file), its message naming the file;
//  - or metrics: the run's numbers finite, its clearance ≥ 0 (none without agents), its
//    progress within the path;
// never a crash, a sanitizer report, another exception (an internal error, a std::exception
// from deep in the run) or a physics blow-up: a scenario and car within their limits keep the
// physics sane, so PhysicsUnstable / PhysicsWarning / MujocoError are findings too.

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <system_error>

#include "twin/episode/episode.h"
#include "twin/io/input_error.h"
#include "twin/scenario/scenario.h"

namespace {

namespace fs = std::filesystem;
namespace tw = ddp::twin;

constexpr const char* kScenarioLabel = "fuzz.yaml";
constexpr const char* kCarSeparator = "\n#%car.yaml\n";
constexpr double kMaxSimSeconds = 1.5;

void Check(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "twin_run_fuzz: %s\n", what);
  __builtin_trap();
}

fs::path SourceModels() { return fs::path(DDPLAN_SOURCE_DIR) / "models"; }

// A models folder whose car.yaml the fuzzer writes: every other entry links to the project's
// models/ (scenes, car.xml), made once per process.
const fs::path& FuzzModels() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("twin_run_fuzz_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    for (const auto& e : fs::directory_iterator(SourceModels())) {
      if (e.path().filename() != "car.yaml") fs::create_symlink(e.path(), d / e.path().filename());
    }
    return d;
  }();
  return dir;
}

std::string ShippedCar() {
  std::ifstream in(SourceModels() / "car.yaml");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool Finite(double x) { return std::isfinite(x); }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const size_t cut = input.find(kCarSeparator);
  const std::string scenario_text = input.substr(0, cut);
  static const std::string shipped_car = ShippedCar();
  const std::string car_text = cut == std::string::npos
                                   ? shipped_car
                                   : input.substr(cut + std::string(kCarSeparator).size());
  const fs::path car_file = FuzzModels() / "car.yaml";

  std::optional<tw::Scenario> parsed;
  try {
    parsed = tw::ParseScenario(scenario_text, kScenarioLabel, FuzzModels());
  } catch (const tw::InputError& e) {
    Check(std::string(e.what()).rfind(std::string(kScenarioLabel) + ":", 0) == 0,
          "a scenario error that does not name the file");
    return 0;
  }
  {
    std::ofstream out(car_file, std::ios::trunc | std::ios::binary);
    out << car_text;
    Check(static_cast<bool>(out), "cannot write the fuzzed car.yaml");
  }
  tw::Scenario& sc = *parsed;
  sc.duration = std::min(sc.duration, kMaxSimSeconds);  // a second or two of sim time
  tw::EpisodeOptions options;  // memory bridge, lock-step, the scenario's seed
  try {
    const tw::RunMetrics m = tw::RunEpisode(sc, FuzzModels(), options);
    // FORMATS.md §4: null (here infinity) in a scenario without agents
    Check(sc.agents.empty() ? m.min_clearance_m == HUGE_VAL
                            : Finite(m.min_clearance_m) && m.min_clearance_m >= 0.0,
          "clearance");
    Check(Finite(m.progress_m) && m.progress_m <= sc.ego.path.length() + 1e-6, "progress");
    Check(Finite(m.min_speed_mps) && Finite(m.max_decel_mps2) && Finite(m.rms_jerk_mps3),
          "speed metrics");
  } catch (const tw::InputError& e) {
    // only the car file can be bad here: the scenario passed its own checks
    Check(std::string(e.what()).rfind(car_file.string() + ":", 0) == 0,
          "an input error during the run that does not name the car file");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "twin_run_fuzz: the run ended with: %s\n", e.what());
    __builtin_trap();
  }
  return 0;
}
