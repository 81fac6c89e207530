#include "twin/sense/external_feed.h"

#include <utility>

namespace ddp::twin {

namespace {

std::unique_ptr<UdpReceiver> Bind(const std::string& option, const std::string& spec) {
  if (spec.empty()) return nullptr;
  return std::make_unique<UdpReceiver>(option, ParseUdpSpec(option, spec));
}

// the inputs name each source by the address it is bound to (the port chosen for 0)
ExternalInputsSpec SpecOf(const UdpReceiver* localisation, const UdpReceiver* agents) {
  ExternalInputsSpec spec;
  if (localisation != nullptr) spec.localisation = localisation->bound().ToString();
  if (agents != nullptr) spec.agents = agents->bound().ToString();
  return spec;
}

}  // namespace

ExternalFeed::ExternalFeed(const ExternalFeedOptions& options, std::vector<std::string> agent_names)
    : localisation_(Bind("--localisation", options.localisation)),
      agents_(Bind("--agents", options.agents)),
      inputs_(SpecOf(localisation_.get(), agents_.get()), std::move(agent_names)) {}

void ExternalFeed::Drain(UdpReceiver& socket, ExternalSource source, double now) {
  for (int k = 0; k < kMaxDatagramsPerTick; ++k) {
    std::size_t full_size = 0;
    const std::optional<std::string> datagram = socket.Receive(kMaxDatagramBytes, full_size);
    if (!datagram) return;
    inputs_.Offer(source, *datagram, full_size, now);
  }
}

void ExternalFeed::Amend(double now, planner::TickInput& in) {
  if (localisation_) Drain(*localisation_, ExternalSource::kLocalisation, now);
  if (agents_) Drain(*agents_, ExternalSource::kAgents, now);
  inputs_.Amend(now, in);
}

std::optional<UdpEndpoint> ExternalFeed::localisation_endpoint() const {
  if (!localisation_) return std::nullopt;
  return localisation_->bound();
}

std::optional<UdpEndpoint> ExternalFeed::agents_endpoint() const {
  if (!agents_) return std::nullopt;
  return agents_->bound();
}

}  // namespace ddp::twin
