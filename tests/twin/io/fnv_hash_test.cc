// FNV-1a 64 (twin/io/fnv_hash.h) against the published test vectors, chaining, and HexId.

#include "twin/io/fnv_hash.h"

#include <gtest/gtest.h>

namespace ddp::twin {
namespace {

TEST(FnvHashTest, MatchesThePublishedVectors) {
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ULL);  // the offset basis
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(FnvHashTest, ChainingHashesTheConcatenation) {
  EXPECT_EQ(Fnv1a64("bar", Fnv1a64("foo")), Fnv1a64("foobar"));
  EXPECT_NE(Fnv1a64(std::string_view("a\0b", 3)), Fnv1a64("ab"));  // every byte counts
}

TEST(FnvHashTest, HexIdIsSixteenLowerCaseDigits) {
  EXPECT_EQ(HexId(0x85944171f73967e8ULL), "85944171f73967e8");
  EXPECT_EQ(HexId(0), "0000000000000000");
  EXPECT_EQ(HexId(0xABCULL), "0000000000000abc");
}

}  // namespace
}  // namespace ddp::twin
