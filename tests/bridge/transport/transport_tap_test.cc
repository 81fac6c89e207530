#include "bridge/transport/transport_tap.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bridge/transport/memory_pipe.h"

namespace ddp::bridge {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Seen {
  TransportTap::Direction direction;
  Bytes bytes;
};

TEST(TransportTap, ShowsWhatGoesOutAndComesInAndForwardsItUnchanged) {
  MemoryPipe pipe;
  TransportTap tap(pipe.a());
  std::vector<Seen> seen;
  tap.SetObserver([&seen](TransportTap::Direction d, std::span<const std::uint8_t> b) {
    seen.push_back({d, Bytes(b.begin(), b.end())});
  });
  const Bytes out = {2, 1, 4, 0x40, 0x84, 3};
  ASSERT_TRUE(tap.Write(out));
  Bytes at_b;
  ASSERT_TRUE(pipe.b().Read(at_b));
  EXPECT_EQ(at_b, out);  // forwarded as written

  const Bytes reply = {2, 2, 9, 8, 7, 3};
  ASSERT_TRUE(pipe.b().Write(reply));
  Bytes in = {0xAA};  // Read appends: the tap shows only what this read appended
  ASSERT_TRUE(tap.Read(in));
  EXPECT_EQ(in, (Bytes{0xAA, 2, 2, 9, 8, 7, 3}));
  ASSERT_EQ(seen.size(), 2U);
  EXPECT_EQ(seen[0].direction, TransportTap::Direction::kOut);
  EXPECT_EQ(seen[0].bytes, out);
  EXPECT_EQ(seen[1].direction, TransportTap::Direction::kIn);
  EXPECT_EQ(seen[1].bytes, reply);

  // a read with nothing to read shows nothing
  ASSERT_TRUE(tap.Read(in));
  EXPECT_EQ(seen.size(), 2U);
  EXPECT_EQ(tap.name(), pipe.a().name());
}

TEST(TransportTap, ShowsNoFailedWriteAndReportsTheInnerStatus) {
  MemoryPipe pipe;
  TransportTap tap(pipe.a());
  int calls = 0;
  tap.SetObserver([&calls](TransportTap::Direction, std::span<const std::uint8_t>) { ++calls; });
  pipe.Break("unplugged");
  EXPECT_FALSE(tap.Write(Bytes{1, 2, 3}));
  EXPECT_EQ(calls, 0);
  EXPECT_FALSE(tap.status().ok);
  EXPECT_EQ(tap.status().error, pipe.a().status().error);
}

}  // namespace
}  // namespace ddp::bridge
