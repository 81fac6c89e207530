#include "bridge/transport/serial_transport.h"

#include <fcntl.h>
#include <grp.h>
#include <gtest/gtest.h>
#include <linux/capability.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "bridge/transport/pty_transport.h"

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

// Whether this process may open a terminal that another holds exclusively: TIOCEXCL binds
// everyone but a process with CAP_SYS_ADMIN (tty_ioctl(4)).
bool HasCapSysAdmin() {
  __user_cap_header_struct header{_LINUX_CAPABILITY_VERSION_3, 0};
  __user_cap_data_struct data[2] = {};
  if (::syscall(SYS_capget, &header, data) != 0) return false;
  return ((data[CAP_SYS_ADMIN / 32].effective >> (CAP_SYS_ADMIN % 32)) & 1U) != 0;
}

// OpenError(path) in a child process without privileges: as root the child makes the
// terminal accessible and becomes nobody (65534), so the exclusivity binds it as it binds a
// second driver started by a user; the result comes back through a pipe.
std::string UnprivilegedOpenError(const std::string& path) {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return std::string("pipe: ") + std::strerror(errno);
  const pid_t child = ::fork();
  if (child < 0) return std::string("fork: ") + std::strerror(errno);
  if (child == 0) {
    ::close(fds[0]);
    constexpr int kNobody = 65534;
    std::string result;
    if (::geteuid() == 0 && (::chmod(path.c_str(), 0666) != 0 || ::setgroups(0, nullptr) != 0 ||
                             ::setgid(kNobody) != 0 || ::setuid(kNobody) != 0)) {
      result = std::string("dropping to nobody: ") + std::strerror(errno);
    } else if (HasCapSysAdmin()) {
      result = "the child still has CAP_SYS_ADMIN";
    } else {
      result = OpenError(path);
    }
    const bool written =
        ::write(fds[1], result.data(), result.size()) == static_cast<ssize_t>(result.size());
    ::_exit(written ? 0 : 1);
  }
  ::close(fds[1]);
  std::string result;
  char buf[256];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    result.append(buf, static_cast<size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) result += " (the child failed)";
  return result;
}

TEST(SerialTransportTest, ANonExistentDeviceIsAnErrorNamingIt) {
  EXPECT_EQ(OpenError("/dev/ttyDDPLAN_NO_SUCH_DEVICE"),
            "serial /dev/ttyDDPLAN_NO_SUCH_DEVICE: open: No such file or directory");
}

TEST(SerialTransportTest, ADeviceThatIsNoTerminalIsAnErrorNamingIt) {
  EXPECT_EQ(OpenError("/dev/null"), "serial /dev/null: not a terminal device");
}

// A second driver (the user's, without privileges) cannot open the port while the first holds
// it; before the first opened it, the same child could.
TEST(SerialTransportTest, ASecondOpenOfTheSamePortIsRefused) {
  PtyTransport pty;
  ASSERT_EQ(UnprivilegedOpenError(pty.slave_path()), "");
  SerialTransport first(pty.slave_path());
  EXPECT_EQ(UnprivilegedOpenError(pty.slave_path()),
            "serial " + pty.slave_path() + ": open: Device or resource busy");
}

// Closing gives the port back even while another end keeps the terminal open (the pty's
// master and slave here, as a VESC's driver would): exclusivity is the terminal's, not the
// descriptor's.
TEST(SerialTransportTest, ThePortIsFreeAgainOnceTheFirstCloses) {
  PtyTransport pty;
  { SerialTransport first(pty.slave_path()); }
  EXPECT_EQ(UnprivilegedOpenError(pty.slave_path()), "");
}

// What the exclusivity cannot do: a process with CAP_SYS_ADMIN (root here and in CI) opens
// the port anyway, one without it is refused.
TEST(SerialTransportTest, OnlyCapSysAdminOpensAnExclusivePortAnyway) {
  PtyTransport pty;
  SerialTransport first(pty.slave_path());
  EXPECT_EQ(
      OpenError(pty.slave_path()),
      HasCapSysAdmin() ? "" : "serial " + pty.slave_path() + ": open: Device or resource busy");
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
