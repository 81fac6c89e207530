#pragma once

/// @file
/// Localisation and traffic from outside, between the datagrams and the stack's TickInput
/// (README "Localisation and traffic from outside"): each datagram's messages are checked and
/// counted (a bad one dropped, never fatal), the newest fix replaces the twin's localisation,
/// and an agent's newest track replaces its virtual observation; an input that goes quiet
/// makes the run stale, which `twin run` answers with the lost link's stop (exit 6). No
/// sockets here (twin/sense/external_feed owns them), so every rule is tested on its own.

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "planner/stack/autonomy_stack.h"
#include "twin/sense/external_message.h"
#include "twin/sense/input_counters.h"

namespace ddp::twin {

/// Which outside input a datagram came in on.
enum class ExternalSource { kLocalisation, kAgents };

/// The outside inputs of a run: each given one's source as messages name it, and how old
/// their messages may get (s, on the run clock).
struct ExternalInputsSpec {
  std::optional<std::string> localisation;  ///< "udp:127.0.0.1:5600", if --localisation is
  std::optional<std::string> agents;        ///< if --agents is
  /// A fix older than this is late, and localisation that gave none for longer is stale.
  /// 0.5 s: five missed fixes of a 10 Hz localiser (the twin's own rate); the estimator rides
  /// odometry alone meanwhile, 1 m at the car's 2 m/s, under the 1.46 m RSS stopping distance
  /// at that speed (robustness.md), so the stop comes before the unanchored drive is a
  /// stopping distance long.
  double localisation_stale_s = 0.5;
  /// A track older than this is late, and an agent once tracked that has no track for longer
  /// is stale. 1.0 s, longer than localisation's: an unseen agent is still predicted along
  /// its hypotheses, but past ten planning cycles a 1 m/s pedestrian is 1 m from where it was
  /// seen, well past its 0.1 m margin.
  double tracks_stale_s = 1.0;
  /// An input that has taken no message this long after the run's start is stale: a sender
  /// that is not running, or that sends to another port.
  double start_timeout_s = 2.0;
  /// A message stamped further ahead of the run clock than this is dropped (DropReason::
  /// kFuture): a sender whose clock runs ahead would be trusted into the future.
  double future_tolerance_s = 0.1;
};

class ExternalInputs final {
 public:
  /// `agent_names`: the scenario's agents in StackConfig order (tracks match them by id).
  ExternalInputs(ExternalInputsSpec spec, std::vector<std::string> agent_names);

  /// One datagram that arrived on `source` by run time `now`; `full_size` is its length
  /// (larger than datagram.size() when it was cut at the receive buffer). Counts and keeps
  /// what it holds; never throws for its content.
  void Offer(ExternalSource source, std::string_view datagram, std::size_t full_size, double now);

  /// Called just before stack.Tick (EpisodeOptions::amend_input): with --localisation, the
  /// newest fix taken since the last call replaces the twin's (none if none came); with
  /// --agents, at a planning tick (observations filled in), each agent with a track taken
  /// since the last planning tick gets it as its observation, and an agent tracked before
  /// but not since gets none; agents never tracked keep their virtual observation (an agent
  /// is tracked from its first track that is neither late nor in the future). Then checks
  /// staleness at `now`.
  void Amend(double now, planner::TickInput& in);

  /// Why the inputs are stale as of the last Amend ("localisation udp:...: no fix for 0.52 s
  /// (stale after 0.50 s)"), or nothing.
  const std::optional<std::string>& stale() const { return stale_; }

  /// Each given input's counts, keyed "localisation" and "agents".
  std::map<std::string, ExternalInputReport> Report() const;

 private:
  void Take(ExternalSource source, std::string_view line, double now);
  void TakeFix(const ExternalFix& fix, double now);
  void TakeTrack(const ExternalTrack& track, double now);
  std::optional<std::string> CheckStale(double now) const;
  InputCounters& CountersOf(ExternalSource source);

  ExternalInputsSpec spec_;
  std::vector<std::string> agents_;
  InputCounters localisation_counts_, agents_counts_;
  std::optional<double> last_fix_stamp_;
  std::optional<planner::LocalisationFix> pending_fix_;
  bool any_track_ = false;
  std::vector<std::optional<double>> last_track_stamp_;  // per agent
  std::vector<std::optional<planner::AgentObservation>> pending_tracks_;
  std::vector<std::optional<double>> last_observed_;  // per agent: the stack's newest t
  // per agent: since when it is tracked from outside (its virtual observations stopped)
  std::vector<std::optional<double>> real_since_;
  std::optional<std::string> stale_;
};

}  // namespace ddp::twin
