#include "twin/sense/udp_receiver.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include "planner/core/plain_number.h"
#include "twin/io/input_error.h"

namespace ddp::twin {

namespace {

std::string Errno() { return std::strerror(errno); }

}  // namespace

std::string UdpEndpoint::ToString() const { return "udp:" + host + ":" + std::to_string(port); }

UdpEndpoint ParseUdpSpec(const std::string& option, const std::string& spec) {
  const auto bad = [&](const std::string& why) {
    return InputError(option + " " + spec + ": " + why);
  };
  constexpr char kPrefix[] = "udp:";
  if (spec.rfind(kPrefix, 0) != 0) throw bad("must be udp:HOST:PORT (HOST a dotted IPv4 address)");
  const std::string rest = spec.substr(sizeof(kPrefix) - 1);
  const std::size_t colon = rest.rfind(':');
  if (colon == std::string::npos) throw bad("must be udp:HOST:PORT, the port is missing");
  UdpEndpoint e;
  e.host = rest.substr(0, colon);
  if (e.host == "localhost") e.host = "127.0.0.1";
  in_addr addr{};
  if (inet_pton(AF_INET, e.host.c_str(), &addr) != 1) {
    throw bad("HOST '" + e.host + "' is not a dotted IPv4 address (as 127.0.0.1)");
  }
  const std::optional<std::int64_t> port = planner::ParsePlainInteger(rest.substr(colon + 1));
  if (!port || *port < 0 || *port > 65535) throw bad("PORT must be a whole number in [0, 65535]");
  e.port = static_cast<std::uint16_t>(*port);
  return e;
}

UdpReceiver::UdpReceiver(const std::string& option, const UdpEndpoint& endpoint) {
  const std::string what = option + " " + endpoint.ToString();
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw InputError(what + ": cannot open a UDP socket: " + Errno());
  sockaddr_in sa{};
  sa.sin_family = AF_INET;
  sa.sin_port = htons(endpoint.port);
  inet_pton(AF_INET, endpoint.host.c_str(), &sa.sin_addr);  // checked by ParseUdpSpec
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&sa), sizeof sa) != 0) {
    const std::string why = Errno();
    ::close(fd_);
    throw InputError(what + ": cannot bind: " + why);
  }
  socklen_t len = sizeof sa;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&sa), &len);
  bound_ = {endpoint.host, ntohs(sa.sin_port)};
}

UdpReceiver::~UdpReceiver() { ::close(fd_); }

std::optional<std::string> UdpReceiver::Receive(std::size_t max_bytes, std::size_t& full_size) {
  std::string buf(max_bytes + 1, '\0');
  // MSG_TRUNC: the datagram's real length comes back even when the buffer holds less
  const ssize_t n = ::recv(fd_, buf.data(), buf.size(), MSG_TRUNC);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return std::nullopt;
    throw std::runtime_error("UDP receive on " + bound_.ToString() + ": " + Errno());
  }
  full_size = static_cast<std::size_t>(n);
  buf.resize(std::min(full_size, buf.size()));
  return buf;
}

}  // namespace ddp::twin
