#pragma once

/// @file
/// A UDP socket that outside inputs arrive on (`--localisation udp:HOST:PORT`, `--agents
/// udp:HOST:PORT`): bound to an IPv4 address, non-blocking, drained by the loop once per
/// tracking tick, so no thread and no queue of ours (the kernel's receive buffer is the queue).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ddp::twin {

/// Where a receiver binds: an IPv4 address and a port (0: any free one).
struct UdpEndpoint {
  std::string host;  ///< dotted IPv4, as 127.0.0.1 (or 0.0.0.0: every interface)
  std::uint16_t port = 0;
  /// "udp:HOST:PORT".
  std::string ToString() const;
};

/// Parses "udp:HOST:PORT" (HOST dotted IPv4, or localhost for 127.0.0.1; PORT 0–65535).
/// Throws InputError naming `option` ("--agents udp:x: ...").
UdpEndpoint ParseUdpSpec(const std::string& option, const std::string& spec);

/// A bound, non-blocking UDP socket; closed by the destructor.
class UdpReceiver final {
 public:
  /// Binds; throws InputError naming `option` when it cannot (address in use, not local).
  UdpReceiver(const std::string& option, const UdpEndpoint& endpoint);
  ~UdpReceiver();
  UdpReceiver(const UdpReceiver&) = delete;
  UdpReceiver& operator=(const UdpReceiver&) = delete;

  /// The address and port it is bound to (the port the kernel chose for port 0).
  const UdpEndpoint& bound() const { return bound_; }

  /// One datagram waiting, or nothing when none is. `full_size` gets its whole length, which
  /// exceeds the returned bytes (at most max_bytes + 1 kept) when it was longer: so an
  /// oversized one is told apart without holding it. Throws std::runtime_error on a socket
  /// error other than "nothing waiting".
  std::optional<std::string> Receive(std::size_t max_bytes, std::size_t& full_size);

 private:
  int fd_ = -1;
  UdpEndpoint bound_;
};

}  // namespace ddp::twin
