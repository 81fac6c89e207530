#include "bridge/serial_transport.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <memory>
#include <string>
#include <vector>

#include "bridge/pty_transport.h"

namespace ddp::bridge {
namespace {

using Bytes = std::vector<std::uint8_t>;

std::string OpenError(const std::string& path) {
  try {
    SerialTransport t(path);
  } catch (const TransportError& e) {
    return e.what();
  }
  return "";
}

TEST(SerialTransportTest, ANonExistentDeviceIsAnErrorNamingIt) {
  EXPECT_EQ(OpenError("/dev/ttyDDPLAN_NO_SUCH_DEVICE"),
            "serial /dev/ttyDDPLAN_NO_SUCH_DEVICE: open: No such file or directory");
}

TEST(SerialTransportTest, ADeviceThatIsNoTerminalIsAnErrorNamingIt) {
  EXPECT_EQ(OpenError("/dev/null"), "serial /dev/null: not a terminal device");
}

TEST(SerialTransportTest, ASecondOpenOfTheSamePortIsRefused) {
  PtyTransport pty;
  SerialTransport first(pty.slave_path());
  const std::string error = OpenError(pty.slave_path());
  if (::geteuid() == 0) GTEST_SKIP() << "root may open an exclusive terminal anyway";
  EXPECT_NE(error.find("serial " + pty.slave_path() + ": open: "), std::string::npos) << error;
}

TEST(SerialTransportTest, UnpluggingIsALostLinkNotAHang) {
  auto pty = std::make_unique<PtyTransport>();
  SerialTransport serial(pty->slave_path());
  ASSERT_TRUE(serial.Write(Bytes{1, 2, 3}));
  pty.reset();  // the device goes away (for a pty: its master closes)
  Bytes got;
  EXPECT_FALSE(serial.Read(got));
  EXPECT_FALSE(serial.status().ok);
  EXPECT_EQ(serial.status().error.rfind("serial /dev/pts/", 0), 0u) << serial.status().error;
  EXPECT_FALSE(serial.Write(Bytes{4}));
  EXPECT_TRUE(serial.WaitReadable(1.0));  // returns at once: there is a failure to see
}

}  // namespace
}  // namespace ddp::bridge
