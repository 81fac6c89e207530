#pragma once

// A UDP sender for the tests of the outside inputs: a real socket on IPv4 loopback that sends
// datagrams to a receiver's port, as a motion-capture bridge or a tracker would.

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>

namespace ddp::twin::testing {

class UdpTestSender final {
 public:
  explicit UdpTestSender(std::uint16_t port) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    if (fd_ < 0) throw std::runtime_error(std::string("socket: ") + std::strerror(errno));
    to_.sin_family = AF_INET;
    to_.sin_port = htons(port);
    to_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  }
  ~UdpTestSender() { ::close(fd_); }
  UdpTestSender(const UdpTestSender&) = delete;
  UdpTestSender& operator=(const UdpTestSender&) = delete;

  /// Sends one datagram; on loopback it is in the receiver's queue when this returns.
  void Send(const std::string& datagram) const {
    const ssize_t n = ::sendto(fd_, datagram.data(), datagram.size(), 0,
                               reinterpret_cast<const sockaddr*>(&to_), sizeof to_);
    if (n != static_cast<ssize_t>(datagram.size())) {
      throw std::runtime_error(std::string("sendto: ") + std::strerror(errno));
    }
  }

 private:
  int fd_;
  sockaddr_in to_{};
};

}  // namespace ddp::twin::testing
