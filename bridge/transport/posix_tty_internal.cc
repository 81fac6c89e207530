#include "bridge/transport/posix_tty_internal.h"

#include <termios.h>

#include <cerrno>
#include <cstring>

namespace ddp::bridge::internal {

std::string ErrnoMessage(const std::string& name, const char* action, int error) {
  return name + ": " + action + ": " + std::strerror(error);
}

void MakeRaw(int fd, const std::string& name) {
  termios tio{};
  if (tcgetattr(fd, &tio) != 0) throw TransportError(ErrnoMessage(name, "tcgetattr", errno));
  cfmakeraw(&tio);
  tio.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS | CSIZE);
  tio.c_cflag |= CS8 | CLOCAL | CREAD;
  // VMIN 1 (O_NONBLOCK keeps reads from waiting): with VMIN 0 Linux returns 0 for "no data",
  // and 0 could no longer mean a hang-up
  tio.c_cc[VMIN] = 1;
  tio.c_cc[VTIME] = 0;
  if (cfsetispeed(&tio, B115200) != 0 || cfsetospeed(&tio, B115200) != 0) {
    throw TransportError(ErrnoMessage(name, "cfsetspeed 115200", errno));
  }
  if (tcsetattr(fd, TCSANOW, &tio) != 0) {
    throw TransportError(ErrnoMessage(name, "tcsetattr (raw 115200 8N1)", errno));
  }
}

}  // namespace ddp::bridge::internal
