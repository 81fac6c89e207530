#include "twin/io/shard_spec.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace ddp::twin {
namespace {

TEST(ShardSpecTest, IOfNIsReadAndEmptyIsTheWholeSet) {
  EXPECT_EQ(ParseShard("").index, 0);
  EXPECT_EQ(ParseShard("").count, 1);
  const ShardSpec s = ParseShard("3/8");
  EXPECT_EQ(s.index, 3);
  EXPECT_EQ(s.count, 8);
  EXPECT_EQ(ParseShard("0/1").count, 1);
  EXPECT_EQ(ParseShard("999999998/999999999").index, 999999998);
}

TEST(ShardSpecTest, AnythingElseNamesTheOptionAndTheText) {
  for (const char* bad : {"1/1", "3/2", "0/0", "-1/2", "+1/2", " 1/2", "1/2 ", "1", "1/", "/2",
                          "nan/2", "1/2/3", "0x1/2", "1.0/2", "1234567890/1234567891"}) {
    try {
      ParseShard(bad);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()),
                "--shard " + std::string(bad) + ": expected I/N with 0 <= I < N");
    }
  }
}

}  // namespace
}  // namespace ddp::twin
