#pragma once

/// @file
/// What the pseudo-terminal and the serial device share: a non-blocking file descriptor of a
/// terminal in raw mode, read and written with every fault turned into a lost-link status.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "bridge/transport/transport.h"

namespace ddp::bridge {

/// How long a write waits for room in a full output buffer before the link counts as lost:
/// 115200 baud drains the 4 KiB a terminal buffers in 0.36 s, so 0.5 s means nobody reads.
inline constexpr double kTtyWriteTimeout = 0.5;

/// A Transport over a terminal file descriptor it owns (opened non-blocking).
class TtyTransport : public Transport {
 public:
  /// Closes the descriptor (public: owners may hold it as a Transport or as itself).
  ~TtyTransport() override;
  bool Write(std::span<const std::uint8_t> bytes) override;
  bool Read(std::vector<std::uint8_t>& out) override;
  bool WaitReadable(double timeout) override;
  const TransportStatus& status() const override { return status_; }
  const std::string& name() const override { return name_; }

 protected:
  /// Takes ownership of `fd` (closed on destruction).
  TtyTransport(int fd, std::string name);
  int fd() const { return fd_; }

 private:
  bool Fail(const char* action, int error);

  int fd_;
  std::string name_;
  TransportStatus status_;
};

}  // namespace ddp::bridge
