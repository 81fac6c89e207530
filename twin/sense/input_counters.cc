#include "twin/sense/input_counters.h"

#include <array>
#include <cstddef>
#include <string>

namespace ddp::twin {

std::string_view DropReasonName(DropReason reason) {
  // in kAllDropReasons' order, which is the enum's
  static constexpr std::array<std::string_view, kAllDropReasons.size()> kNames = {
      "malformed", "oversized", "unknown_id", "out_of_order", "late", "future", "non_finite"};
  return kNames.at(static_cast<std::size_t>(reason));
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
