#include "twin/scenario/variant_random.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <set>

namespace ddp::twin {
namespace {

TEST(VariantRandom, SplitMix64MatchesTheReferenceOutput) {
  // the first outputs of the reference splitmix64.c (Vigna) seeded with 0: state += gamma,
  // then the mix; SplitMix64(k·gamma) is its (k+1)-th output
  EXPECT_EQ(SplitMix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(SplitMix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
}

TEST(VariantRandom, EachCoordinateChangesTheBits) {
  const std::uint64_t base = VariantBits(1, 2, 3);
  EXPECT_EQ(VariantBits(1, 2, 3), base);
  std::set<std::uint64_t> seen = {base,
                                  VariantBits(2, 2, 3),
                                  VariantBits(1, 3, 3),
                                  VariantBits(1, 2, 4),
                                  VariantBits(2, 1, 3),
                                  VariantBits(3, 2, 1)};
  EXPECT_EQ(seen.size(), 6u);
}

TEST(VariantRandom, ConversionsStayInTheirRanges) {
  EXPECT_EQ(UnitInterval(0), 0.0);
  EXPECT_LT(UnitInterval(~0ULL), 1.0);
  EXPECT_EQ(PickIndex(0, 3), 0u);
  EXPECT_EQ(PickIndex(~0ULL, 3), 2u);
  EXPECT_EQ(PickIndex(~0ULL, 1), 0u);
  EXPECT_EQ(UniformIn(0, 2.0, 3.0), 2.0);
  EXPECT_LE(UniformIn(~0ULL, 2.0, 3.0), 3.0);
  EXPECT_EQ(UniformIn(12345, 0.5, 0.5), 0.5);
  // the draws cover the range: 1000 of them fall in each tenth about 100 times
  int tenths[10] = {};
  for (std::uint64_t i = 0; i < 1000; ++i) ++tenths[PickIndex(VariantBits(9, i, 0), 10)];
  for (int n : tenths) {
    EXPECT_GT(n, 60);
    EXPECT_LT(n, 140);
  }
}

}  // namespace
}  // namespace ddp::twin
