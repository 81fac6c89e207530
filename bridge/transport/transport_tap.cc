#include "bridge/transport/transport_tap.h"

#include <cstddef>

namespace ddp::bridge {

bool TransportTap::Write(std::span<const std::uint8_t> bytes) {
  const bool ok = inner_.Write(bytes);
  // a failed write may have sent part of the bytes, but which part is unknown: not shown
  if (ok && observer_ && !bytes.empty()) observer_(Direction::kOut, bytes);
  return ok;
}

bool TransportTap::Read(std::vector<std::uint8_t>& out) {
  const std::size_t before = out.size();
  const bool ok = inner_.Read(out);
  // bytes read before a fault are still appended (Transport::Read): they are shown too
  if (observer_ && out.size() > before) {
    observer_(Direction::kIn, std::span<const std::uint8_t>(out).subspan(before));
  }
  return ok;
}

}  // namespace ddp::bridge
