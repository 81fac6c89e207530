#pragma once

/// @file
/// FNV-1a 64 (Fowler–Noll–Vo, variant 1a, 64-bit: offset basis 0xcbf29ce484222325, prime
/// 0x100000001b3), the hash behind run ids and manifest hashes: tiny, fixed by its definition
/// (the same bytes give the same hash on every host and build), and enough to tell apart the
/// runs of one manifest. Not a cryptographic hash: a shard is trusted not to forge ids.

#include <cstdint>
#include <string>
#include <string_view>

namespace ddp::twin {

/// FNV-1a 64 of `bytes`, continuing from `hash` (so several pieces hash as their concatenation).
std::uint64_t Fnv1a64(std::string_view bytes, std::uint64_t hash = 0xcbf29ce484222325ULL);

/// `hash` as 16 lower-case hex digits, most significant first.
std::string HexId(std::uint64_t hash);

}  // namespace ddp::twin
