#pragma once

/// @file
/// A POSIX serial device as a Transport: the VESC's USB CDC port on the car (/dev/ttyACM0),
/// or the slave of a PtyTransport when rehearsing.

#include <string>

#include "bridge/transport/tty_transport.h"

namespace ddp::bridge {

/// An open serial device: raw, 115200 baud 8N1, no flow control, non-blocking, exclusive
/// (TIOCEXCL: a second driver on the same port would interleave frames). Unplugging shows as
/// a failed status ("serial /dev/ttyACM0: read: Input/output error (device gone)"), not a
/// hang.
class SerialTransport final : public TtyTransport {
 public:
  /// Opens `path` and flushes what the kernel buffered before; throws TransportError naming
  /// the device ("serial /dev/ttyACM9: open: No such file or directory").
  explicit SerialTransport(const std::string& path);
  ~SerialTransport() override;

 private:
  static int Open(const std::string& path);
};

}  // namespace ddp::bridge
