#include "twin/sense/input_counters.h"

#include <gtest/gtest.h>

namespace ddp::twin {
namespace {

TEST(InputCountersTest, TheJsonHasEveryReasonAndTheSummaryOnlyThoseThatHappened) {
  InputCounters c;
  c.datagrams = 5;
  c.accepted = 3;
  c.Drop(DropReason::kLate);
  c.Drop(DropReason::kOutOfOrder);
  EXPECT_EQ(c.DroppedTotal(), 2u);
  const nlohmann::json j = ToJson(ExternalInputReport{"udp:127.0.0.1:9", c});
  EXPECT_EQ(j["source"], "udp:127.0.0.1:9");
  EXPECT_EQ(j["datagrams"], 5);
  EXPECT_EQ(j["accepted"], 3);
  ASSERT_EQ(j["dropped"].size(), kAllDropReasons.size());
  EXPECT_EQ(j["dropped"]["late"], 1);
  EXPECT_EQ(j["dropped"]["out_of_order"], 1);
  EXPECT_EQ(j["dropped"]["malformed"], 0);
  EXPECT_EQ(Describe(c), "5 datagrams, 3 taken, 2 dropped (out_of_order 1, late 1)");
  EXPECT_EQ(Describe(InputCounters{}), "0 datagrams, 0 taken, 0 dropped");
}

TEST(InputCountersTest, EveryReasonHasItsOwnName) {
  for (const DropReason a : kAllDropReasons) {
    for (const DropReason b : kAllDropReasons) {
      if (a != b) {
        EXPECT_NE(DropReasonName(a), DropReasonName(b));
      }
    }
  }
}

}  // namespace
}  // namespace ddp::twin
