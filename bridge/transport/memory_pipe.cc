#include "bridge/transport/memory_pipe.h"

#include <utility>

namespace ddp::bridge {

MemoryPipe::MemoryPipe() : a_(to_a_, to_b_, "memory pipe a"), b_(to_b_, to_a_, "memory pipe b") {}

void MemoryPipe::Break(const std::string& reason) {
  to_a_.clear();
  to_b_.clear();
  a_.Fail(reason);
  b_.Fail(reason);
}

MemoryPipe::End::End(std::deque<std::uint8_t>& in, std::deque<std::uint8_t>& out, std::string name)
    : in_(in), out_(out), name_(std::move(name)) {}

bool MemoryPipe::End::Write(std::span<const std::uint8_t> bytes) {
  if (!status_.ok) return false;
  out_.insert(out_.end(), bytes.begin(), bytes.end());
  return true;
}

bool MemoryPipe::End::Read(std::vector<std::uint8_t>& out) {
  if (!status_.ok) return false;
  out.insert(out.end(), in_.begin(), in_.end());
  in_.clear();
  return true;
}

bool MemoryPipe::End::WaitReadable(double /*timeout*/) {
  // lock-step: nothing can arrive while this end waits, so never wait
  return !status_.ok || !in_.empty();
}

void MemoryPipe::End::Fail(const std::string& reason) {
  if (!status_.ok) return;
  status_ = {false, name_ + ": " + reason};
}

}  // namespace ddp::bridge
