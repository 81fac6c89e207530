#include "bridge/transport/memory_pipe.h"

#include <gtest/gtest.h>

#include <vector>

namespace ddp::bridge {
namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(MemoryPipeTest, EachEndReadsWhatTheOtherWrote) {
  MemoryPipe pipe;
  const Bytes hello = {0x02, 0x01, 0x04, 0x40, 0x84, 0x03};
  EXPECT_TRUE(pipe.a().Write(hello));
  EXPECT_TRUE(pipe.a().Write(Bytes{0x00}));
  EXPECT_EQ(pipe.pending_for_b(), 7u);
  EXPECT_TRUE(pipe.b().WaitReadable(1.0));
  EXPECT_FALSE(pipe.a().WaitReadable(1.0));  // nothing for a
  Bytes got;
  EXPECT_TRUE(pipe.b().Read(got));
  EXPECT_EQ(got, (Bytes{0x02, 0x01, 0x04, 0x40, 0x84, 0x03, 0x00}));
  got.clear();
  EXPECT_TRUE(pipe.a().Read(got));
  EXPECT_TRUE(got.empty());
  EXPECT_TRUE(pipe.b().Write(Bytes{0x7f}));
  EXPECT_TRUE(pipe.a().Read(got));
  EXPECT_EQ(got, Bytes{0x7f});
  EXPECT_EQ(pipe.a().name(), "memory pipe a");
}

TEST(MemoryPipeTest, ABrokenPipeFailsBothEndsForGood) {
  MemoryPipe pipe;
  pipe.a().Write(Bytes{1, 2, 3});
  pipe.Break("cable pulled");
  Bytes got;
  EXPECT_FALSE(pipe.b().Read(got));
  EXPECT_TRUE(got.empty());
  EXPECT_FALSE(pipe.a().Write(Bytes{1}));
  EXPECT_FALSE(pipe.a().status().ok);
  EXPECT_EQ(pipe.b().status().error, "memory pipe b: cable pulled");
  EXPECT_TRUE(pipe.a().WaitReadable(0.0));  // a failure is something to react to
}

}  // namespace
}  // namespace ddp::bridge
