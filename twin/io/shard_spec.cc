#include "twin/io/shard_spec.h"

#include "twin/io/input_error.h"

namespace ddp::twin {
namespace {

// A whole number of one to nine plain digits (so it fits an int), or -1.
int Digits(const std::string& s) {
  if (s.empty() || s.size() > 9 || s.find_first_not_of("0123456789") != std::string::npos) {
    return -1;
  }
  return std::stoi(s);
}

}  // namespace

ShardSpec ParseShard(const std::string& text) {
  if (text.empty()) return {};
  const size_t slash = text.find('/');
  const int index = slash == std::string::npos ? -1 : Digits(text.substr(0, slash));
  const int count = slash == std::string::npos ? -1 : Digits(text.substr(slash + 1));
  if (index < 0 || count < 1 || index >= count) {
    throw InputError("--shard " + text + ": expected I/N with 0 <= I < N");
  }
  return {index, count};
}

}  // namespace ddp::twin
