#pragma once

/// @file
/// `--localisation udp:HOST:PORT` and `--agents udp:HOST:PORT` of `twin run`: their sockets and
/// the ExternalInputs behind them. Amend drains every socket (non-blocking, at most
/// kMaxDatagramsPerTick each, so a flood cannot stall a tick) into the inputs and amends the
/// tick's TickInput; stale() is what ends the run.

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planner/stack/autonomy_stack.h"
#include "twin/sense/external_inputs.h"
#include "twin/sense/udp_receiver.h"

namespace ddp::twin {

/// Datagrams read per socket per tracking tick; the rest wait in the kernel for the next.
/// 256 at 50 Hz is 12800 a second, far above a tracker's rate (tens of agents at 10–100 Hz).
inline constexpr int kMaxDatagramsPerTick = 256;

/// The options as given: empty when not given.
struct ExternalFeedOptions {
  std::string localisation;  ///< --localisation
  std::string agents;        ///< --agents
  bool Any() const { return !localisation.empty() || !agents.empty(); }
};

class ExternalFeed final {
 public:
  /// Parses and binds the given options; throws InputError naming the option (a bad spec, a
  /// port in use). `agent_names`: the scenario's agents in order.
  ExternalFeed(const ExternalFeedOptions& options, std::vector<std::string> agent_names);

  /// EpisodeOptions::amend_input: drains the sockets (each datagram arriving at `now`), then
  /// ExternalInputs::Amend.
  void Amend(double now, planner::TickInput& in);

  /// Why the outside inputs went stale, or nothing (EpisodeOptions::stop's answer).
  const std::optional<std::string>& stale() const { return inputs_.stale(); }
  /// The bound sockets (their ports when 0 was asked for).
  std::optional<UdpEndpoint> localisation_endpoint() const;
  std::optional<UdpEndpoint> agents_endpoint() const;
  /// The counts per input, for the run's metrics.
  std::map<std::string, ExternalInputReport> Report() const { return inputs_.Report(); }

 private:
  void Drain(UdpReceiver& socket, ExternalSource source, double now);

  std::unique_ptr<UdpReceiver> localisation_, agents_;
  ExternalInputs inputs_;
};

}  // namespace ddp::twin
