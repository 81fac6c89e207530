// Reading our own JSON back (twin/io/json_field.h): missing fields and formats named, shard
// specs round-trip and are bounded.

#include "twin/io/json_field.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ddp::twin {
namespace {

TEST(JsonFieldTest, AMissingFieldIsNamed) {
  const nlohmann::json j = {{"a", 1}};
  EXPECT_EQ(JsonField(j, "a"), 1);
  try {
    (void)JsonField(j, "b");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "missing field b");
  }
  EXPECT_THROW((void)JsonField(nlohmann::json::array(), "a"), std::invalid_argument);
}

TEST(JsonFieldTest, TheFormatMustBeTheOneExpected) {
  EXPECT_NO_THROW(RequireJsonFormat({{"format", "x 1"}}, "x 1"));
  EXPECT_THROW(RequireJsonFormat({{"format", "x 2"}}, "x 1"), std::invalid_argument);
  EXPECT_THROW(RequireJsonFormat({{"other", 1}}, "x 1"), std::invalid_argument);
}

TEST(JsonFieldTest, AShardSpecRoundTripsAndIsBounded) {
  const ShardSpec s = ShardSpecFromJson(ToJson(ShardSpec{2, 7}));
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 7);
  EXPECT_THROW(ShardSpecFromJson({{"index", 7}, {"count", 7}}), std::invalid_argument);
  EXPECT_THROW(ShardSpecFromJson({{"index", 0}, {"count", 0}}), std::invalid_argument);
  EXPECT_THROW(ShardSpecFromJson({{"index", -1}, {"count", 2}}), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::twin
