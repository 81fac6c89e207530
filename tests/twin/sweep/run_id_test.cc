// Run ids (twin/sweep/run_id.h): fixed by their fields, every field counts, the scenario's
// content hash follows its file's bytes and its margins.

#include "twin/sweep/run_id.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "tests/twin/crossing_scenario.h"
#include "twin/io/input_error.h"
#include "twin/io/model_paths.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;

TEST(RunIdTest, EveryFieldChangesTheId) {
  const RunIdFields base{"0123456789abcdef", "ped=walks_on", "multi", 0, "none", 0.0};
  const std::string id = RunId(base);
  EXPECT_EQ(id.size(), 16u);
  EXPECT_EQ(RunId(base), id);  // a function of the fields alone
  RunIdFields f = base;
  f.scenario_hash = "0123456789abcdee";
  EXPECT_NE(RunId(f), id);
  f = base;
  f.truth = "ped=stops";
  EXPECT_NE(RunId(f), id);
  f = base;
  f.planner = "conservative";
  EXPECT_NE(RunId(f), id);
  f = base;
  f.seed_index = 1;
  EXPECT_NE(RunId(f), id);
  f = base;
  f.perturbation = "noise";
  EXPECT_NE(RunId(f), id);
  f = base;
  f.level = 1e-17;  // all digits: no two levels share an id
  EXPECT_NE(RunId(f), id);
}

TEST(RunIdTest, PerturbationTextKeepsEveryDigit) {
  EXPECT_EQ(PerturbationText({}), "none");
  RunPerturbation p;
  p.latency_s = 0.1;
  p.speed_scale = 1.3;
  EXPECT_EQ(PerturbationText(p), "latency=0.10000000000000001;speed=1.3");
}

TEST(RunIdTest, TheContentHashFollowsTheFileAndTheMargins) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("run_id_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "crossing.yaml";
  const std::string yaml = testing::CrossingScenarioYaml("crossing", "3.0", "walks_on");
  std::ofstream(file) << yaml;
  Scenario sc = LoadScenario(file, ModelsDir());
  const std::string hash = ScenarioContentHash(sc);
  EXPECT_EQ(hash.size(), 16u);
  EXPECT_EQ(ScenarioContentHash(LoadScenario(file, ModelsDir())), hash);
  OverrideMargins(sc, 0.25);
  EXPECT_NE(ScenarioContentHash(sc), hash);
  std::ofstream(file) << yaml << "# a comment is an edit too\n";
  EXPECT_NE(ScenarioContentHash(LoadScenario(file, ModelsDir())), hash);
  fs::remove_all(dir);
  EXPECT_THROW(ScenarioContentHash(sc), InputError);  // the file is gone
}

}  // namespace
}  // namespace ddp::twin
