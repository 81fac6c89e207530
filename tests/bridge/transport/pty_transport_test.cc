#include "bridge/transport/pty_transport.h"

#include <gtest/gtest.h>

#include <vector>

#include "bridge/transport/serial_transport.h"
#include "tests/bridge/transport/transport_test_util.h"

namespace ddp::bridge {
namespace {

using Bytes = std::vector<std::uint8_t>;
using testing::ReadAtLeast;

// every byte a cooked terminal would eat, translate or echo
Bytes EveryByte() {
  Bytes all;
  for (int i = 0; i < 256; ++i) all.push_back(static_cast<std::uint8_t>(i));
  return all;
}

TEST(PtyTransportTest, BytesCrossRawInBothDirections) {
  PtyTransport pty;
  EXPECT_EQ(pty.slave_path().rfind("/dev/pts/", 0), 0u) << pty.slave_path();
  EXPECT_EQ(pty.name(), "pty " + pty.slave_path());
  SerialTransport far(pty.slave_path());
  const Bytes all = EveryByte();
  ASSERT_TRUE(pty.Write(all));
  EXPECT_EQ(ReadAtLeast(far, all.size()), all);
  ASSERT_TRUE(far.Write(all)) << far.status().error;
  EXPECT_EQ(ReadAtLeast(pty, all.size()), all);
  // no echo came back to the writer
  Bytes extra;
  EXPECT_TRUE(pty.Read(extra));
  EXPECT_TRUE(far.Read(extra));
  EXPECT_TRUE(extra.empty());
}

TEST(PtyTransportTest, ReadsSilenceBeforeAndAfterTheFarEnd) {
  PtyTransport pty;
  Bytes got;
  EXPECT_TRUE(pty.Read(got));  // nobody opened the slave yet: silence, not EIO
  EXPECT_TRUE(got.empty());
  EXPECT_FALSE(pty.WaitReadable(0.0));
  {
    SerialTransport far(pty.slave_path());
    ASSERT_TRUE(far.Write(Bytes{0x42}));
    EXPECT_EQ(ReadAtLeast(pty, 1), Bytes{0x42});
  }
  EXPECT_TRUE(pty.Read(got));  // the far end closed: still silence, as a VESC sees it
  EXPECT_TRUE(pty.status().ok);
  SerialTransport again(pty.slave_path());  // and it can be opened again
  EXPECT_TRUE(again.status().ok);
}

}  // namespace
}  // namespace ddp::bridge
