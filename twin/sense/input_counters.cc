#include "twin/sense/input_counters.h"

#include <string>

namespace ddp::twin {

std::string_view DropReasonName(DropReason reason) {
  switch (reason) {
    case DropReason::kMalformed:
      return "malformed";
    case DropReason::kOversized:
      return "oversized";
    case DropReason::kUnknownId:
      return "unknown_id";
    case DropReason::kOutOfOrder:
      return "out_of_order";
    case DropReason::kLate:
      return "late";
    case DropReason::kFuture:
      return "future";
    case DropReason::kNonFinite:
      return "non_finite";
  }
  return "unknown";
}

std::uint64_t InputCounters::DroppedTotal() const {
  std::uint64_t n = 0;
  for (const std::uint64_t d : dropped) n += d;
  return n;
}

nlohmann::json ToJson(const InputCounters& c) {
  nlohmann::json dropped = nlohmann::json::object();
  for (const DropReason r : kAllDropReasons) dropped[std::string(DropReasonName(r))] = c.Dropped(r);
  return {{"datagrams", c.datagrams}, {"accepted", c.accepted}, {"dropped", dropped}};
}

nlohmann::json ToJson(const ExternalInputReport& r) {
  nlohmann::json j = ToJson(r.counts);
  j["source"] = r.source;
  return j;
}

std::string Describe(const InputCounters& c) {
  std::string why;
  for (const DropReason r : kAllDropReasons) {
    if (c.Dropped(r) == 0) continue;
    why += (why.empty() ? "" : ", ") + std::string(DropReasonName(r)) + " " +
           std::to_string(c.Dropped(r));
  }
  return std::to_string(c.datagrams) + " datagrams, " + std::to_string(c.accepted) + " taken, " +
         std::to_string(c.DroppedTotal()) + " dropped" + (why.empty() ? "" : " (" + why + ")");
}

}  // namespace ddp::twin
