#pragma once

// Reading a real terminal in tests: bytes cross a pty asynchronously, so a reader waits for
// what it expects, up to a generous cap that only a broken kernel path would reach.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "bridge/transport/transport.h"

namespace ddp::bridge::testing {

/// Reads until `count` bytes have arrived, the transport fails, or `cap_s` of real time.
inline std::vector<std::uint8_t> ReadAtLeast(Transport& t, std::size_t count, double cap_s = 2.0) {
  std::vector<std::uint8_t> got;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(cap_s);
  while (got.size() < count && std::chrono::steady_clock::now() < deadline) {
    t.WaitReadable(0.05);
    if (!t.Read(got)) break;
  }
  return got;
}

}  // namespace ddp::bridge::testing
