#pragma once

/// @file
/// The random draws of `twin generate` (twin/scenario/scenario_family.h): counter-based, a pure
/// function of (seed, variant index, parameter index), so variant 7 is the same whatever the
/// count, the order it is made in or the machine. SplitMix64 (Steele, Lea, Flood: "Fast
/// splittable pseudorandom number generators", OOPSLA 2014) is integer arithmetic only, and the
/// conversions below are exact or one correctly rounded operation: no
/// std::uniform_real_distribution, whose output the standard leaves to the implementation.

#include <cstddef>
#include <cstdint>

namespace ddp::twin {

/// SplitMix64's output function applied to x + the golden gamma: a bijection of 64-bit words
/// whose outputs for successive x pass BigCrush.
std::uint64_t SplitMix64(std::uint64_t x);

/// 64 random bits for `parameter` of variant `index` under `seed`.
std::uint64_t VariantBits(std::uint64_t seed, std::uint64_t index, std::uint64_t parameter);

/// The top 53 bits as a double in [0, 1), exactly (a multiple of 2^-53).
double UnitInterval(std::uint64_t bits);

/// An index in [0, n) from the bits, n ≥ 1 (⌊UnitInterval · n⌋, exact for n < 2^53).
std::size_t PickIndex(std::uint64_t bits, std::size_t n);

/// lo + (hi − lo) · UnitInterval(bits) with one rounding (std::fma), so in [lo, hi] on every
/// IEEE machine whatever the compiler contracts; lo ≤ hi, both finite.
double UniformIn(std::uint64_t bits, double lo, double hi);

}  // namespace ddp::twin
