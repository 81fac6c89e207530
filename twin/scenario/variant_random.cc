#include "twin/scenario/variant_random.h"

#include <algorithm>
#include <cmath>

namespace ddp::twin {

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27U)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31U);
}

std::uint64_t VariantBits(std::uint64_t seed, std::uint64_t index, std::uint64_t parameter) {
  // chained: each coordinate goes through the whole mix before the next is folded in, so
  // (seed, index) pairs that differ in one bit give unrelated streams
  return SplitMix64(SplitMix64(SplitMix64(seed) ^ index) ^ parameter);
}

double UnitInterval(std::uint64_t bits) {
  constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
  return static_cast<double>(bits >> 11U) * kTwoToMinus53;
}

std::size_t PickIndex(std::uint64_t bits, std::size_t n) {
  const auto i = static_cast<std::size_t>(UnitInterval(bits) * static_cast<double>(n));
  return std::min(i, n - 1);
}

double UniformIn(std::uint64_t bits, double lo, double hi) {
  return std::min(hi, std::fma(hi - lo, UnitInterval(bits), lo));
}

}  // namespace ddp::twin
