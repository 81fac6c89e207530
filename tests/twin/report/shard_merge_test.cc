// What both merges share (twin/report/shard_merge.h), on hand-made shards: each id once,
// equal duplicates dropped, a disagreement or a foreign id an InputError naming it, the
// missing ids in the manifest's order, at most kMissingIdsListed of them named.

#include "twin/report/shard_merge.h"

#include <gtest/gtest.h>

#include <sstream>

#include "twin/io/input_error.h"

namespace ddp::twin {
namespace {

ShardRuns Shard(const std::string& file, const std::vector<std::string>& ids, int value = 1) {
  ShardRuns s{file, ids, {}};
  for (size_t i = 0; i < ids.size(); ++i) s.result.push_back({{"v", value}});
  return s;
}

TEST(ShardMergeTest, TakesEachRunOnceAndNamesTheMissing) {
  const std::vector<std::string> manifest = {"a", "b", "c", "d"};
  const MergedRuns m = MergeById(manifest, {Shard("s0", {"a", "c"}), Shard("s1", {"c"})});
  ASSERT_EQ(m.from.size(), 4u);
  ASSERT_TRUE(m.from[2]);
  EXPECT_EQ(m.from[2]->shard, 0u);  // the first shard that had it
  EXPECT_EQ(m.from[2]->run, 1u);
  EXPECT_EQ(m.duplicates, 1u);
  EXPECT_EQ(m.missing, (std::vector<std::string>{"b", "d"}));
}

TEST(ShardMergeTest, DisagreeingShardsAndForeignRunsAreInputErrors) {
  try {
    MergeById({"a"}, {Shard("s0", {"a"}, 1), Shard("s1", {"a"}, 2)});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "run a: s0 and s1 hold different results");
  }
  try {
    MergeById({"a"}, {Shard("s0", {"z"})});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "s0: run 'z' is not in the manifest");
  }
  EXPECT_THROW(RequireSameManifest("f1", "m1", "f0", "m0"), InputError);
  EXPECT_NO_THROW(RequireSameManifest("f1", "m0", "f0", "m0"));
}

TEST(ShardMergeTest, NamesTheFirstMissingIdsAndCountsTheRest) {
  std::vector<std::string> manifest;
  for (int i = 0; i < 12; ++i) manifest.push_back("id" + std::to_string(i));
  const MergedRuns m = MergeById(manifest, {});
  std::ostringstream log;
  ReportMissing("report", m, false, log);
  EXPECT_NE(log.str().find("12 of the manifest's 12 runs are in no shard: id0 id1"),
            std::string::npos)
      << log.str();
  EXPECT_NE(log.str().find("id9 and 2 more; nothing written"), std::string::npos) << log.str();
  EXPECT_EQ(log.str().find("id10"), std::string::npos);
  std::ostringstream none;
  ReportMissing("report", MergeById({"a"}, {Shard("s0", {"a"})}), false, none);
  EXPECT_EQ(none.str(), "");
}

TEST(ShardMergeTest, WithoutWallClockDropsOnlyTheWallClock) {
  const nlohmann::json j = {{"wall_time_s", 1.0}, {"plan_ms", {{"max", 2.0}}}, {"cycles", 3}};
  EXPECT_EQ(WithoutWallClock(j), nlohmann::json({{"cycles", 3}}));
}

}  // namespace
}  // namespace ddp::twin
