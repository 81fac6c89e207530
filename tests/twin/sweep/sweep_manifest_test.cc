// The sweep's manifest (twin/sweep/sweep_manifest.h): the hash follows the ids, their order,
// the solver and the firmware; the shard record round-trips and a bad one is named.

#include "twin/sweep/sweep_manifest.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ddp::twin {
namespace {

TEST(SweepManifestTest, TheHashFollowsTheIdsAndWhatChangesTheRuns) {
  const std::string h = SweepManifestHash({"a", "b"}, "", "");
  EXPECT_EQ(h.size(), 16u);
  EXPECT_EQ(SweepManifestHash({"a", "b"}, "", ""), h);
  EXPECT_NE(SweepManifestHash({"b", "a"}, "", ""), h);
  EXPECT_NE(SweepManifestHash({"a"}, "", ""), h);
  EXPECT_NE(SweepManifestHash({"a", "b"}, "ipopt", ""), h);
  EXPECT_NE(SweepManifestHash({"a", "b"}, "", "6.05"), h);
}

TEST(SweepManifestTest, TheShardRecordRoundTrips) {
  const SweepShardRecord r{"0123456789abcdef", {"a", "b"}, {1, 3}, {"/x/s.yaml"}, 0.25, "", "6.05"};
  const SweepShardRecord back = SweepShardRecordFromJson(ToJson(r));
  EXPECT_EQ(ToJson(back), ToJson(r));  // every field
  EXPECT_EQ(back.margin, 0.25);
  EXPECT_EQ(SweepShardRecordPath("out/s.json"), "out/s.json.shard.json");

  nlohmann::json bad = ToJson(r);
  bad.erase("ids");
  EXPECT_THROW(SweepShardRecordFromJson(bad), std::invalid_argument);
  bad = ToJson(r);
  bad["ids"] = 3;  // a type error is an invalid_argument too
  EXPECT_THROW(SweepShardRecordFromJson(bad), std::invalid_argument);
  bad = ToJson(r);
  bad["format"] = "ddplan report shard 1";
  EXPECT_THROW(SweepShardRecordFromJson(bad), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::twin
