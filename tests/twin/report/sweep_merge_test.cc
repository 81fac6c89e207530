// `twin sweep merge` (twin/report/sweep_merge.h) end to end: the merge of a sweep's 3 shards
// is the whole sweep — the same table and --json (wall clock aside), and the relative
// expectations the shards left unchecked checked, one failing as in the whole sweep —; a
// shard given twice is merged once; a missing shard exits 1 naming its runs' ids; a shard of
// another manifest exits 2 naming its record.

#include "twin/report/sweep_merge.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/twin/crossing_scenario.h"
#include "tests/twin/shard_test_support.h"
#include "tests/twin/twin_cli_runner.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::CliRun, testing::Quote, testing::ReadAll, testing::RunTwin;

// multi against conservative twice as fast: fails; most_likely at most twice as slow: holds.
// Cases 0-2 are walks_on's multi, most_likely, conservative: shards of 3 part all three.
const std::string kExpectations = R"(expectations:
  - planner: multi
    truth: {ped: walks_on}
    time_to_goal_vs: {planner: conservative, at_most_ratio: 0.5}
  - planner: most_likely
    truth: {ped: walks_on}
    time_to_goal_vs: {planner: conservative, at_most_ratio: 2.0}
)";

class SweepMergeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::FreshTestDir("twin_sweep_merge");
    scenario_ = dir_ / "merge_sweep.yaml";
    std::ofstream(scenario_) << testing::CrossingScenarioYaml("merge_sweep", "8.0", "walks_on")
                             << kExpectations;
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun Sweep(const std::string& args) {
    return RunTwin("sweep " + Quote(scenario_) + " " + args, dir_);
  }
  // the shards I/3 for I in `which`, each in dir_/NAME-I.json
  std::vector<fs::path> Shards(const std::string& name, const std::vector<int>& which,
                               const std::string& extra = "") {
    std::vector<fs::path> files;
    for (int i : which) {
      files.push_back(dir_ / (name + "-" + std::to_string(i) + ".json"));
      const CliRun r =
          Sweep(extra + " --shard " + std::to_string(i) + "/3 --json " + Quote(files.back()));
      EXPECT_EQ(r.status, 0) << r.out << r.err;  // the failing expectation: unchecked in shards
      EXPECT_TRUE(fs::exists(files.back().string() + ".shard.json"));
    }
    return files;
  }
  CliRun Merge(const fs::path& out, const std::vector<fs::path>& shards,
               const std::string& extra = "") {
    return RunTwin(testing::MergeArgs("sweep merge --json ", out, shards, extra), dir_);
  }

  fs::path dir_, scenario_;
};

TEST_F(SweepMergeTest, TheMergeIsTheWholeSweepWithItsRelativeExpectationsChecked) {
  const CliRun whole = Sweep("--json " + Quote(dir_ / "whole.json"));
  ASSERT_EQ(whole.status, 1) << whole.out << whole.err;  // multi is not twice as fast
  const std::vector<fs::path> shards = Shards("s", {0, 1, 2});
  const CliRun merged = Merge(dir_ / "merged.json", shards);
  EXPECT_EQ(merged.status, 1) << merged.out << merged.err;
  // the table, line for line, then the merge's own line
  EXPECT_EQ(merged.out.substr(0, whole.out.size()), whole.out);
  EXPECT_NE(merged.out.find("FAIL: time_to_goal_s"), std::string::npos) << merged.out;
  EXPECT_NE(merged.out.find("5 passed, 1 failed\n"), std::string::npos) << merged.out;
  const json a = json::parse(ReadAll(dir_ / "whole.json"));
  const json b = json::parse(ReadAll(dir_ / "merged.json"));
  ASSERT_EQ(a.size(), 6u);
  EXPECT_EQ(testing::RunsWithoutWallClock(a), testing::RunsWithoutWallClock(b));
  for (const json& run : b) EXPECT_TRUE(run["expectations_unchecked"].empty()) << run;

  // the same runs named alike by --manifest
  const CliRun manifest = Sweep("--manifest");
  ASSERT_EQ(manifest.status, 0) << manifest.err;
  for (const json& run : a) {
    EXPECT_NE(manifest.out.find("\n" + run["id"].get<std::string>() + "\tmerge_sweep\t"),
              std::string::npos);
  }
}

TEST_F(SweepMergeTest, AShardGivenTwiceIsMergedOnce) {
  const std::vector<fs::path> shards = Shards("s", {0, 1, 2});
  EXPECT_EQ(Merge(dir_ / "once.json", shards).status, 1);
  const CliRun r = Merge(dir_ / "twice.json", {shards[0], shards[1], shards[2], shards[1]});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("(2 duplicate run(s) dropped)"), std::string::npos) << r.out;
  EXPECT_EQ(testing::RunsWithoutWallClock(json::parse(ReadAll(dir_ / "once.json"))),
            testing::RunsWithoutWallClock(json::parse(ReadAll(dir_ / "twice.json"))));
}

TEST_F(SweepMergeTest, AMissingShardExits1NamingItsRuns) {
  const std::vector<fs::path> shards = Shards("s", {0, 2});
  const CliRun r = Merge(dir_ / "merged.json", shards);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "merged.json"));
  EXPECT_NE(r.err.find("2 of the manifest's 6 runs are in no shard"), std::string::npos) << r.err;
  const CliRun manifest = Sweep("--manifest --shard 1/3");
  const std::vector<std::string> ids = testing::ManifestIds(manifest.out);
  EXPECT_EQ(ids.size(), 2u);
  for (const std::string& id : ids) EXPECT_NE(r.err.find(id), std::string::npos) << id;
  const CliRun partial = Merge(dir_ / "partial.json", shards, "--allow-missing");
  EXPECT_EQ(partial.status, 1);  // a sweep with runs missing did not pass
  EXPECT_EQ(json::parse(ReadAll(dir_ / "partial.json")).size(), 4u);
}

TEST_F(SweepMergeTest, AShardOfAnotherManifestExits2NamingItsRecord) {
  const std::vector<fs::path> a = Shards("a", {0});
  const std::vector<fs::path> b = Shards("b", {1}, "--margin 0.3");
  const CliRun r = Merge(dir_ / "merged.json", {a[0], b[0]});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(b[0].string() + ".shard.json: a shard of manifest"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "merged.json"));
}

}  // namespace
}  // namespace ddp::twin
