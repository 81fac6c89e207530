#include "twin/sense/udp_receiver.h"

#include <gtest/gtest.h>

#include <string>

#include "tests/twin/sense/udp_test_sender.h"
#include "twin/io/input_error.h"

namespace ddp::twin {
namespace {

void ExpectBadSpec(const std::string& spec, const std::string& mention) {
  try {
    (void)ParseUdpSpec("--agents", spec);
    ADD_FAILURE() << "accepted " << spec;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("--agents " + spec + ": ", 0), 0u) << what;
    EXPECT_NE(what.find(mention), std::string::npos) << what;
  }
}

TEST(UdpReceiverTest, ParsesUdpHostPort) {
  const UdpEndpoint e = ParseUdpSpec("--agents", "udp:127.0.0.1:5600");
  EXPECT_EQ(e.host, "127.0.0.1");
  EXPECT_EQ(e.port, 5600);
  EXPECT_EQ(e.ToString(), "udp:127.0.0.1:5600");
  EXPECT_EQ(ParseUdpSpec("--agents", "udp:localhost:0").host, "127.0.0.1");
  EXPECT_EQ(ParseUdpSpec("--agents", "udp:0.0.0.0:65535").port, 65535);
}

TEST(UdpReceiverTest, BadSpecsNameTheOption) {
  ExpectBadSpec("", "must be udp:HOST:PORT");
  ExpectBadSpec("tcp:127.0.0.1:5", "must be udp:HOST:PORT");
  ExpectBadSpec("udp:127.0.0.1", "port is missing");
  ExpectBadSpec("udp:127.0.0.1:", "PORT must be");
  ExpectBadSpec("udp:127.0.0.1:65536", "PORT must be");
  ExpectBadSpec("udp:127.0.0.1:-1", "PORT must be");
  ExpectBadSpec("udp:127.0.0.1:0x10", "PORT must be");
  ExpectBadSpec("udp:example.org:5", "not a dotted IPv4");
  ExpectBadSpec("udp:::1:5", "not a dotted IPv4");
}

TEST(UdpReceiverTest, ReceivesOnLoopbackWithoutBlockingAndTellsOversizedApart) {
  UdpReceiver r("--agents", {"127.0.0.1", 0});
  ASSERT_NE(r.bound().port, 0);
  std::size_t size = 0;
  EXPECT_FALSE(r.Receive(16, size)) << "nothing sent: returns at once";
  testing::UdpTestSender sender(r.bound().port);
  sender.Send("hello");
  sender.Send(std::string(100, 'x'));
  const auto a = r.Receive(16, size);
  ASSERT_TRUE(a);
  EXPECT_EQ(*a, "hello");
  EXPECT_EQ(size, 5u);
  const auto b = r.Receive(16, size);
  ASSERT_TRUE(b);
  EXPECT_EQ(size, 100u) << "the whole length, though only 17 bytes are kept";
  EXPECT_EQ(b->size(), 17u);
  EXPECT_FALSE(r.Receive(16, size));
}

TEST(UdpReceiverTest, APortInUseIsBadInputNamingTheOption) {
  UdpReceiver first("--localisation", {"127.0.0.1", 0});
  try {
    UdpReceiver second("--agents", first.bound());
    ADD_FAILURE() << "bound twice";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--agents " + first.bound().ToString() + ": cannot bind"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ddp::twin
