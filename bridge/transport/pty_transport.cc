#include "bridge/transport/pty_transport.h"

#include <fcntl.h>
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <utility>

#include "bridge/transport/posix_tty_internal.h"

namespace ddp::bridge {

PtyTransport::Opened PtyTransport::Open() {
  const std::string what = "pty";
  const int master = ::posix_openpt(O_RDWR | O_NOCTTY | O_CLOEXEC);
  if (master < 0) throw TransportError(internal::ErrnoMessage(what, "posix_openpt", errno));
  try {
    if (::grantpt(master) != 0)
      throw TransportError(internal::ErrnoMessage(what, "grantpt", errno));
    if (::unlockpt(master) != 0) {
      throw TransportError(internal::ErrnoMessage(what, "unlockpt", errno));
    }
    char path[256];
    if (::ptsname_r(master, path, sizeof path) != 0) {
      throw TransportError(internal::ErrnoMessage(what, "ptsname_r", errno));
    }
    const int flags = ::fcntl(master, F_GETFL);
    if (flags < 0 || ::fcntl(master, F_SETFL, flags | O_NONBLOCK) != 0) {
      throw TransportError(internal::ErrnoMessage(what, "fcntl O_NONBLOCK", errno));
    }
    const std::string slave_path = path;
    const int slave = ::open(path, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (slave < 0) throw TransportError(internal::ErrnoMessage("pty " + slave_path, "open", errno));
    try {
      // raw on the slave is raw for the terminal: no echo back to us, no byte translation
      internal::MakeRaw(slave, "pty " + slave_path);
    } catch (...) {
      ::close(slave);
      throw;
    }
    return {master, slave, slave_path};
  } catch (...) {
    ::close(master);
    throw;
  }
}

PtyTransport::PtyTransport() : PtyTransport(Open()) {}

PtyTransport::PtyTransport(Opened opened)
    : TtyTransport(opened.master, "pty " + opened.slave_path),
      slave_fd_(opened.slave),
      slave_path_(std::move(opened.slave_path)) {}

PtyTransport::~PtyTransport() { ::close(slave_fd_); }

}  // namespace ddp::bridge
