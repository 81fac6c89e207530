#pragma once

/// @file
/// A pseudo-terminal as a Transport: the real kernel terminal path (termios, buffering,
/// non-blocking I/O) with no hardware, to rehearse the serial link on any machine.

#include <string>

#include "bridge/transport/tty_transport.h"

namespace ddp::bridge {

/// The master side of a new pseudo-terminal, raw mode. The other end opens slave_path() as a
/// serial device (SerialTransport). This object also holds the slave open for its lifetime,
/// so that before the other end opens it, or after it closes it, this side reads silence
/// rather than EIO: what a VESC sees of a host that went away.
class PtyTransport final : public TtyTransport {
 public:
  /// Opens the pair; throws TransportError naming the step that failed.
  PtyTransport();
  ~PtyTransport() override;

  /// The slave device's path (/dev/pts/N), for the other end.
  const std::string& slave_path() const { return slave_path_; }

 private:
  struct Opened {
    int master;
    int slave;
    std::string slave_path;
  };
  static Opened Open();
  explicit PtyTransport(Opened opened);

  int slave_fd_;
  std::string slave_path_;
};

}  // namespace ddp::bridge
