#pragma once

/// @file
/// Two Transports joined in memory: what one end writes, the other reads. No threads and no
/// clock, so a lock-step run through it is deterministic.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>

#include "bridge/transport/transport.h"

namespace ddp::bridge {

/// An in-memory byte pipe with two ends, `a()` and `b()`. Not copyable or movable (the ends
/// point into it); it must outlive everyone who uses an end.
class MemoryPipe final {
 public:
  MemoryPipe();
  MemoryPipe(const MemoryPipe&) = delete;
  MemoryPipe& operator=(const MemoryPipe&) = delete;

  /// The end named "memory pipe a" (conventionally the car's).
  Transport& a() { return a_; }
  /// The end named "memory pipe b" (conventionally the controller's).
  Transport& b() { return b_; }

  /// Breaks the pipe as an unplugged cable would: every later Write and Read on either end
  /// fails with `reason`, and bytes in flight are lost.
  void Break(const std::string& reason);

  /// Bytes written by the other end that `a()` / `b()` has not read yet.
  std::size_t pending_for_a() const { return to_a_.size(); }
  std::size_t pending_for_b() const { return to_b_.size(); }

 private:
  class End final : public Transport {
   public:
    End(std::deque<std::uint8_t>& in, std::deque<std::uint8_t>& out, std::string name);
    bool Write(std::span<const std::uint8_t> bytes) override;
    bool Read(std::vector<std::uint8_t>& out) override;
    bool WaitReadable(double timeout) override;
    const TransportStatus& status() const override { return status_; }
    const std::string& name() const override { return name_; }
    void Fail(const std::string& reason);

   private:
    std::deque<std::uint8_t>& in_;
    std::deque<std::uint8_t>& out_;
    std::string name_;
    TransportStatus status_;
  };

  std::deque<std::uint8_t> to_a_;
  std::deque<std::uint8_t> to_b_;
  End a_;
  End b_;
};

}  // namespace ddp::bridge
