// libFuzzer target for the datagrams of localisation and traffic from outside
// (twin/sense/external_message.h, external_inputs.h): what arrives on --localisation and
// --agents udp: at run time, from anyone on the network.
//
// Input: byte 0 sets the run clock (0–25.5 s) and which input the rest arrives on; the rest
// is one datagram. Oracles beyond "no crash, no sanitizer report, no stall":
//  - every line either parses or throws ExternalMessageError (nothing else escapes);
//  - a parsed message has finite numbers and reads back from its own formatting unchanged;
//  - ExternalInputs counts the datagram once, and each of its lines exactly once (taken or
//    dropped for one reason), and amending a tick never throws.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>

#include "twin/sense/external_inputs.h"
#include "twin/sense/external_message.h"

namespace {

using namespace ddp::twin;

void Check(bool ok) {
  if (!ok) __builtin_trap();
}

bool Finite(const ExternalMessage& m) {
  if (const auto* f = std::get_if<ExternalFix>(&m)) {
    bool ok = std::isfinite(f->stamp) && std::isfinite(f->pose.x) && std::isfinite(f->pose.y) &&
              std::isfinite(f->pose.heading) && (!f->speed || std::isfinite(*f->speed));
    if (f->covariance) {
      for (const double c : *f->covariance) ok = ok && std::isfinite(c);
    }
    return ok;
  }
  const auto& t = std::get<ExternalTrack>(m);
  bool ok = !t.id.empty() && std::isfinite(t.stamp) && std::isfinite(t.x) && std::isfinite(t.y) &&
            std::isfinite(t.heading) && std::isfinite(t.vx) && std::isfinite(t.vy);
  if (t.covariance) {
    for (const double c : *t.covariance) ok = ok && std::isfinite(c);
  }
  return ok;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const double now = 0.1 * (data[0] >> 1);
  const ExternalSource source =
      (data[0] & 1) ? ExternalSource::kAgents : ExternalSource::kLocalisation;
  const std::string_view datagram(reinterpret_cast<const char*>(data + 1), size - 1);

  std::size_t lines = 0;
  for (const std::string_view line : DatagramLines(datagram)) {
    ++lines;
    try {
      const ExternalMessage m = ParseExternalMessage(line);
      Check(Finite(m));
      Check(ParseExternalMessage(FormatExternalMessage(m)) == m);
    } catch (const ExternalMessageError&) {
    }
  }

  ExternalInputsSpec spec;
  spec.localisation = "udp:127.0.0.1:1";
  spec.agents = "udp:127.0.0.1:2";
  ExternalInputs inputs(spec, {"ped", "car"});
  inputs.Offer(source, datagram, datagram.size(), now);
  const char* key = source == ExternalSource::kAgents ? "agents" : "localisation";
  const InputCounters c = inputs.Report().at(key).counts;
  Check(c.datagrams == 1);
  if (datagram.size() > kMaxDatagramBytes) {
    Check(c.accepted == 0 && c.DroppedTotal() == 1 && c.Dropped(DropReason::kOversized) == 1);
  } else {
    Check(c.accepted + c.DroppedTotal() == lines);
  }
  ddp::planner::TickInput in;
  in.now = now;
  in.observations.resize(2);
  inputs.Amend(now, in);
  Check(in.observations.size() == 2);
  return 0;
}
