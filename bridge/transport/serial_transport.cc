#include "bridge/transport/serial_transport.h"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>

#include "bridge/transport/posix_tty_internal.h"

namespace ddp::bridge {

int SerialTransport::Open(const std::string& path) {
  const std::string name = "serial " + path;
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw TransportError(internal::ErrnoMessage(name, "open", errno));
  try {
    if (!::isatty(fd)) throw TransportError(name + ": not a terminal device");
    if (::ioctl(fd, TIOCEXCL) != 0) {
      throw TransportError(internal::ErrnoMessage(name, "ioctl TIOCEXCL", errno));
    }
    internal::MakeRaw(fd, name);
    // bytes from before this process (a previous run's replies) are not answers to us
    ::tcflush(fd, TCIOFLUSH);
  } catch (...) {
    ::close(fd);
    throw;
  }
  return fd;
}

SerialTransport::SerialTransport(const std::string& path)
    : TtyTransport(Open(path), "serial " + path) {}

SerialTransport::~SerialTransport() {
  // exclusivity outlives the descriptor while another holds the terminal open (a pty master)
  ::ioctl(fd(), TIOCNXCL);
}

}  // namespace ddp::bridge
