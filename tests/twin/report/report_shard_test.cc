// A report shard's record (twin/report/report_shard.h) round-trips, results and all, and a
// bad one is named.

#include "twin/report/report_shard.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ddp::twin {
namespace {

ReportShardRecord Record() {
  ReportShardRecord r;
  r.manifest = "0123456789abcdef";
  r.ids = {"a", "b", "c"};
  r.shard = {2, 3};
  r.argv = {"twin", "report", "s.yaml", "--shard", "2/3"};
  r.scenarios = {"s"};
  r.seeds = 2;
  r.perturbations = {{PerturbationKind::kNoise, 3.0}, {PerturbationKind::kShift, -0.5}};
  r.plots = false;
  CaseResult c;
  c.run.metrics.scenario = "s";
  c.run.metrics.planner = "multi";
  c.run.id = "c";
  c.run.seed_index = 1;
  c.speed = {{0.0, 1.5}, {0.02, 1.49}};
  r.results.push_back(c);
  return r;
}

TEST(ReportShardTest, ARecordRoundTrips) {
  const ReportShardRecord r = Record();
  const ReportShardRecord back = ReportShardRecordFromJson(ToJson(r));
  EXPECT_EQ(ToJson(back), ToJson(r));  // every field, results and traces included
  EXPECT_EQ(back.results.at(0).run.id, "c");
  EXPECT_EQ(back.perturbations.at(1).kind, PerturbationKind::kShift);
}

TEST(ReportShardTest, ABadRecordIsNamed) {
  nlohmann::json j = ToJson(Record());
  j.erase("manifest");
  try {
    ReportShardRecordFromJson(j);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "missing field manifest");
  }
  j = ToJson(Record());
  j["perturbations"][0]["kind"] = "wind";
  EXPECT_THROW(ReportShardRecordFromJson(j), std::invalid_argument);
  j = ToJson(Record());
  j["seeds"] = "two";  // a type error is an invalid_argument too
  EXPECT_THROW(ReportShardRecordFromJson(j), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::twin
