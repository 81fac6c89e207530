#pragma once

/// @file
/// `--shard I/N` of `twin sweep` and `twin report`: run only the cases (or groups of cases) i
/// with i mod N = I — the split a batch system (CI matrix, Slurm array, GNU parallel) runs in
/// parallel, each shard reproducible on its own.

#include <string>

namespace ddp::twin {

/// Shard `index` of `count` (0 ≤ index < count).
struct ShardSpec {
  int index = 0;
  int count = 1;
};

/// "I/N" in plain digits; "" is the whole set (0/1). Anything else — signs, spaces, "nan/2",
/// I ≥ N, N < 1, more than nine digits — throws InputError
/// "--shard TEXT: expected I/N with 0 <= I < N".
ShardSpec ParseShard(const std::string& text);

}  // namespace ddp::twin
