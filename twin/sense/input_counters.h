#pragma once

/// @file
/// What became of the datagrams of one outside input (`--localisation udp:`, `--agents udp:`,
/// README "Localisation and traffic from outside"): how many came, how many messages were
/// taken, and why each other one was dropped. A bad datagram is counted, never fatal; the
/// counts go into the run's metrics (FORMATS.md §4, external_inputs) and its summary.

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace ddp::twin {

/// Why a datagram or one message of it was dropped (FORMATS.md §4b).
enum class DropReason {
  kMalformed,   ///< not one JSON object per line of the documented format (or the wrong type)
  kOversized,   ///< the datagram is longer than kMaxDatagramBytes
  kUnknownId,   ///< a track whose id names no agent of the scenario
  kOutOfOrder,  ///< stamp ≤ the last taken stamp of its source (the ego, or that agent)
  kLate,        ///< older than its source's stale age at arrival, on the run clock
  kFuture,      ///< stamped too far ahead of the run clock (ExternalInputsSpec)
  kNonFinite,   ///< a number that is not finite (JSON's 1e999)
};

/// Every reason, in the JSON's order.
inline constexpr std::array<DropReason, 7> kAllDropReasons = {
    DropReason::kMalformed, DropReason::kOversized, DropReason::kUnknownId, DropReason::kOutOfOrder,
    DropReason::kLate,      DropReason::kFuture,    DropReason::kNonFinite};

/// "malformed", "oversized", "unknown_id", "out_of_order", "late", "future", "non_finite".
std::string_view DropReasonName(DropReason reason);

/// The counts of one outside input.
struct InputCounters {
  std::uint64_t datagrams = 0;  ///< datagrams received
  std::uint64_t accepted = 0;   ///< messages taken (a datagram may hold several lines)
  std::array<std::uint64_t, kAllDropReasons.size()> dropped{};  ///< by DropReason

  void Drop(DropReason reason) { ++dropped[static_cast<std::size_t>(reason)]; }
  std::uint64_t Dropped(DropReason reason) const {
    return dropped[static_cast<std::size_t>(reason)];
  }
  std::uint64_t DroppedTotal() const;
};

/// {"datagrams": N, "accepted": N, "dropped": {"malformed": N, ...}} (every reason).
nlohmann::json ToJson(const InputCounters& c);

/// "120 datagrams, 118 taken, 2 dropped (late 1, out_of_order 1)": the summary's words.
std::string Describe(const InputCounters& c);

/// One outside input of a run: where it came from and its counts.
struct ExternalInputReport {
  std::string source;  ///< "udp:127.0.0.1:5600", the address it was bound to
  InputCounters counts;
};

/// {"source": "udp:...", "datagrams": N, "accepted": N, "dropped": {...}}.
nlohmann::json ToJson(const ExternalInputReport& r);

}  // namespace ddp::twin
