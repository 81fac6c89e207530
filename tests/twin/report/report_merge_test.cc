// `twin report merge` (twin/report/report_merge.h) end to end: the merge of N shards is the
// single-machine report (runs.json equal but for the wall clock, report.md and plots equal
// but for the --out quoted) for N = 1, 3, 7 (7 > the 4 groups: empty shards too), a shard given
// twice is merged once, a missing shard exits 1 naming the missing ids (or, allowed, writes a
// partial report), and shards of different manifests exit 2 naming the file.

#include "twin/report/report_merge.h"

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

// 2 truths × 3 planners × 2 seeds: 12 runs in 4 groups
const std::string kArgs = "--seeds 2 --noise none --shift none --speed none --latency none";

// report.md from its command's closing fence on (the command quotes its own --out)
std::string AfterCommand(const std::string& md) { return md.substr(md.find("```\n", 10)); }

class ReportMergeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::FreshTestDir("twin_merge");
    scenario_ = dir_ / "merge_crossing.yaml";
    std::ofstream(scenario_) << testing::CrossingScenarioYaml("merge_crossing", "3.0", "walks_on")
                             << "observation_noise: {position: 0.02, heading: 0.02}\nseed: 3\n";
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun Report(const std::string& args) {
    return RunTwin("report " + Quote(scenario_) + " " + kArgs + " " + args, dir_);
  }
  // the shards I/N for I in `which`, each in dir_/name-I; returns their folders
  std::vector<fs::path> Shards(const std::string& name, int n, const std::string& extra,
                               const std::vector<int>& which) {
    std::vector<fs::path> dirs;
    for (int i : which) {
      dirs.push_back(dir_ / (name + "-" + std::to_string(i)));
      const CliRun r = Report("--jobs 1 " + extra + " --shard " + std::to_string(i) + "/" +
                              std::to_string(n) + " --out " + Quote(dirs.back()));
      EXPECT_EQ(r.status, 0) << r.err;
    }
    return dirs;
  }
  CliRun Merge(const fs::path& out, const std::vector<fs::path>& shards,
               const std::string& extra = "") {
    return RunTwin(testing::MergeArgs("report merge --out ", out, shards, extra), dir_);
  }
  void ExpectSameReport(const fs::path& a, const fs::path& b, bool plots) {
    EXPECT_EQ(testing::RunsWithoutWallClock(json::parse(ReadAll(a / "runs.json"))),
              testing::RunsWithoutWallClock(json::parse(ReadAll(b / "runs.json"))));
    EXPECT_EQ(AfterCommand(ReadAll(a / "report.md")), AfterCommand(ReadAll(b / "report.md")));
    ASSERT_EQ(fs::exists(b / "plots"), plots);
    if (!plots) return;
    size_t files = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(a / "plots")) {
      ++files;
      EXPECT_EQ(ReadAll(e.path()), ReadAll(b / "plots" / e.path().filename())) << e.path();
    }
    EXPECT_GT(files, 0u);
  }

  fs::path dir_, scenario_;
};

TEST_F(ReportMergeTest, TheMergeOfNShardsIsTheSingleRun) {
  const fs::path single = dir_ / "single";
  ASSERT_EQ(Report("--jobs 2 --out " + Quote(single)).status, 0);
  ASSERT_EQ(Report("--no-plots --jobs 2 --out " + Quote(dir_ / "single-np")).status, 0);
  for (const int n : {1, 3, 7}) {
    SCOPED_TRACE(n);
    const bool plots = n == 3;  // drawn once: the plots' bytes are the single run's too
    std::vector<int> all;
    for (int i = 0; i < n; ++i) all.push_back(i);
    const std::vector<fs::path> shards =
        Shards("n" + std::to_string(n), n, plots ? "" : "--no-plots", all);
    const fs::path merged = dir_ / ("merged" + std::to_string(n));
    const CliRun r = Merge(merged, shards);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("(12 runs)"), std::string::npos) << r.out;
    ExpectSameReport(plots ? single : dir_ / "single-np", merged, plots);
    // the merged report quotes the unsharded command with the merge's --out
    const std::string md = ReadAll(merged / "report.md");
    EXPECT_EQ(md.find("--shard"), std::string::npos);
    EXPECT_NE(md.find("--out " + merged.string() + "\n"), std::string::npos) << md;
    EXPECT_FALSE(fs::exists(merged / "shard.json"));  // a merged report is no shard
  }
  // and every run carries its id, the manifest's
  const json runs = json::parse(ReadAll(single / "runs.json"));
  const CliRun manifest = Report("--manifest");
  ASSERT_EQ(manifest.status, 0) << manifest.err;
  for (const json& run : runs) {
    const std::string id = run["report"]["id"];
    EXPECT_EQ(id.size(), 16u);
    EXPECT_NE(manifest.out.find("\n" + id + "\tmerge_crossing\t"), std::string::npos) << id;
  }
}

TEST_F(ReportMergeTest, AShardGivenTwiceIsMergedOnce) {
  const std::vector<fs::path> shards = Shards("s", 3, "--no-plots", {0, 1, 2});
  ASSERT_EQ(Merge(dir_ / "once", shards).status, 0);
  const CliRun r = Merge(dir_ / "twice", {shards[0], shards[1], shards[1], shards[2]});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("dropped"), std::string::npos) << r.out;
  ExpectSameReport(dir_ / "once", dir_ / "twice", false);
}

TEST_F(ReportMergeTest, AMissingShardExits1NamingTheMissingIdsUnlessAllowed) {
  const std::vector<fs::path> shards = Shards("s", 3, "--no-plots", {0, 2});
  const CliRun r = Merge(dir_ / "merged", shards);
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "merged"));
  // shard 1 of 3 held group 1 alone: its 3 runs, named by id
  const CliRun manifest = Report("--manifest --shard 1/3");
  ASSERT_EQ(manifest.status, 0) << manifest.err;
  EXPECT_NE(r.err.find("3 of the manifest's 12 runs are in no shard"), std::string::npos) << r.err;
  const std::vector<std::string> ids = testing::ManifestIds(manifest.out);
  EXPECT_EQ(ids.size(), 3u);
  for (const std::string& id : ids) EXPECT_NE(r.err.find(id), std::string::npos) << id;

  const CliRun partial = Merge(dir_ / "partial", shards, "--allow-missing");
  ASSERT_EQ(partial.status, 0) << partial.err;
  EXPECT_EQ(json::parse(ReadAll(dir_ / "partial" / "runs.json")).size(), 9u);
  EXPECT_NE(ReadAll(dir_ / "partial" / "report.md").find("**partial**"), std::string::npos);
}

TEST_F(ReportMergeTest, ShardsOfDifferentManifestsExit2NamingTheFile) {
  const std::vector<fs::path> a = Shards("a", 2, "--no-plots", {0});
  const std::vector<fs::path> b = Shards("b", 2, "--no-plots --margin 0.3", {1});  // other runs
  const CliRun r = Merge(dir_ / "merged", {a[0], b[0]});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find((b[0] / "shard.json").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("manifest"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "merged"));
  // a folder without a shard.json (an unsharded report) is no shard either
  ASSERT_EQ(Report("--no-plots --out " + Quote(dir_ / "whole")).status, 0);
  const CliRun whole = Merge(dir_ / "merged", {dir_ / "whole"});
  EXPECT_EQ(whole.status, 2);
  EXPECT_NE(whole.err.find("shard.json"), std::string::npos) << whole.err;
}

TEST(UnshardedCommandTest, DropsTheShardAndTakesTheMergesOut) {
  EXPECT_EQ(UnshardedCommand({"twin", "report", "a b.yaml", "--shard", "1/3", "--out", "o.1"}, "m"),
            "twin report a b.yaml --out m");
  EXPECT_EQ(UnshardedCommand({"twin", "report", "x.yaml", "--shard=0/2", "--out=o"}, "m"),
            "twin report x.yaml --out=m");
}

}  // namespace
}  // namespace ddp::twin
