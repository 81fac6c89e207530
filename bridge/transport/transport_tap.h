#pragma once

/// @file
/// A Transport that passes every byte through to another and shows it to an observer on the
/// way: the seam `twin run --record` keeps the VESC frames in and out by (README "Record and
/// replay"). Without an observer it only forwards; with one, it forwards the same bytes in
/// the same calls, so a tapped link behaves exactly as an untapped one.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "bridge/transport/transport.h"

namespace ddp::bridge {

/// Forwards to `inner` (which must outlive it) and reports the bytes written and read.
class TransportTap final : public Transport {
 public:
  /// Which way bytes went: out to the controller (Write) or in from it (Read).
  enum class Direction { kOut, kIn };
  /// Sees the bytes of one Write that succeeded, or the bytes one Read appended (none: not
  /// called). The span is valid during the call.
  using Observer = std::function<void(Direction, std::span<const std::uint8_t>)>;

  explicit TransportTap(Transport& inner) : inner_(inner) {}

  /// Sets (or, with an empty function, clears) the observer.
  void SetObserver(Observer observer) { observer_ = std::move(observer); }

  bool Write(std::span<const std::uint8_t> bytes) override;
  bool Read(std::vector<std::uint8_t>& out) override;
  bool WaitReadable(double timeout) override { return inner_.WaitReadable(timeout); }
  const TransportStatus& status() const override { return inner_.status(); }
  const std::string& name() const override { return inner_.name(); }

 private:
  Transport& inner_;
  Observer observer_;
};

}  // namespace ddp::bridge
