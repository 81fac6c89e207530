#include "bridge/transport/tty_transport.h"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <utility>

#include "bridge/transport/posix_tty_internal.h"

namespace ddp::bridge {

using internal::ErrnoMessage;

TtyTransport::TtyTransport(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}

TtyTransport::~TtyTransport() { ::close(fd_); }

bool TtyTransport::Fail(const char* action, int error) {
  if (status_.ok) {
    std::string message = ErrnoMessage(name_, action, error);
    // what EIO and friends mean on a terminal: the other side went away
    if (error == EIO || error == ENXIO || error == ENODEV) message += " (device gone)";
    status_ = {false, std::move(message)};
  }
  return false;
}

bool TtyTransport::Write(std::span<const std::uint8_t> bytes) {
  // no early return on a failed status: after a read fault a stop may still get through
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() +
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kTtyWriteTimeout));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n > 0) {
      done += static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return Fail("write", errno);
    // output buffer full: wait for room, but never hang on a far end that stopped reading
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now());
    if (left.count() <= 0) {
      if (status_.ok) {
        status_ = {false, name_ + ": write stalled for " +
                              std::to_string(static_cast<int>(kTtyWriteTimeout * 1000)) +
                              " ms (nobody reads the other end)"};
      }
      return false;
    }
    pollfd p{fd_, POLLOUT, 0};
    if (::poll(&p, 1, static_cast<int>(left.count())) < 0 && errno != EINTR) {
      return Fail("poll", errno);
    }
  }
  return true;
}

bool TtyTransport::Read(std::vector<std::uint8_t>& out) {
  if (!status_.ok) return false;
  std::uint8_t chunk[4096];
  for (;;) {
    const ssize_t n = ::read(fd_, chunk, sizeof chunk);
    if (n > 0) {
      out.insert(out.end(), chunk, chunk + n);
      continue;
    }
    if (n == 0) {
      // no data is EAGAIN (non-blocking, VMIN 1); zero is a hang-up
      if (status_.ok) status_ = {false, name_ + ": read: end of file (hung up)"};
      return false;
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return true;
    return Fail("read", errno);
  }
}

bool TtyTransport::WaitReadable(double timeout) {
  if (!status_.ok) return true;
  pollfd p{fd_, POLLIN, 0};
  const int ms = static_cast<int>(std::ceil(std::max(0.0, timeout) * 1000.0));
  const int r = ::poll(&p, 1, ms);
  if (r < 0 && errno != EINTR) {
    Fail("poll", errno);
    return true;
  }
  return r > 0;
}

}  // namespace ddp::bridge
