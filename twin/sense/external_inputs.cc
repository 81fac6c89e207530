#include "twin/sense/external_inputs.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <variant>

#include "twin/io/number_format.h"

namespace ddp::twin {

ExternalInputs::ExternalInputs(ExternalInputsSpec spec, std::vector<std::string> agent_names)
    : spec_(std::move(spec)),
      agents_(std::move(agent_names)),
      last_track_stamp_(agents_.size()),
      pending_tracks_(agents_.size()),
      last_observed_(agents_.size()),
      real_since_(agents_.size()) {}

InputCounters& ExternalInputs::CountersOf(ExternalSource source) {
  return source == ExternalSource::kLocalisation ? localisation_counts_ : agents_counts_;
}

void ExternalInputs::Offer(ExternalSource source, std::string_view datagram, std::size_t full_size,
                           double now) {
  InputCounters& counts = CountersOf(source);
  ++counts.datagrams;
  if (full_size > kMaxDatagramBytes) {
    counts.Drop(DropReason::kOversized);
    return;
  }
  for (const std::string_view line : DatagramLines(datagram)) Take(source, line, now);
}

void ExternalInputs::Take(ExternalSource source, std::string_view line, double now) {
  InputCounters& counts = CountersOf(source);
  ExternalMessage message;
  try {
    message = ParseExternalMessage(line);
  } catch (const ExternalMessageError& e) {
    counts.Drop(e.reason());
    return;
  }
  // each input carries its own kind: a track on the localisation port is a sender's mistake
  const bool is_fix = std::holds_alternative<ExternalFix>(message);
  if (is_fix != (source == ExternalSource::kLocalisation)) {
    counts.Drop(DropReason::kMalformed);
    return;
  }
  if (is_fix) {
    TakeFix(std::get<ExternalFix>(message), now);
  } else {
    TakeTrack(std::get<ExternalTrack>(message), now);
  }
}

void ExternalInputs::TakeFix(const ExternalFix& fix, double now) {
  InputCounters& counts = localisation_counts_;
  if (fix.stamp > now + spec_.future_tolerance_s) return counts.Drop(DropReason::kFuture);
  // before the run (t < 0) is as late as a fix can be
  if (fix.stamp < std::max(0.0, now - spec_.localisation_stale_s)) {
    return counts.Drop(DropReason::kLate);
  }
  if (last_fix_stamp_ && fix.stamp <= *last_fix_stamp_) {
    return counts.Drop(DropReason::kOutOfOrder);
  }
  last_fix_stamp_ = fix.stamp;
  pending_fix_ = planner::LocalisationFix{fix.stamp, fix.pose};
  ++counts.accepted;
}

void ExternalInputs::TakeTrack(const ExternalTrack& track, double now) {
  InputCounters& counts = agents_counts_;
  const auto it = std::find(agents_.begin(), agents_.end(), track.id);
  if (it == agents_.end()) return counts.Drop(DropReason::kUnknownId);
  const auto i = static_cast<std::size_t>(it - agents_.begin());
  if (track.stamp > now + spec_.future_tolerance_s) return counts.Drop(DropReason::kFuture);
  if (track.stamp < std::max(0.0, now - spec_.tracks_stale_s)) {
    return counts.Drop(DropReason::kLate);
  }
  // the agent is real from its first timely track on: its virtual observations stop, even
  // if this one is older than the last of them (below), so a tracker whose clock lags the
  // run's is taken once its stamps pass the agent's last virtual observation
  if (!real_since_[i]) real_since_[i] = now;
  // in order per agent: one tracker may stamp its agents at different times; and never older
  // than what the stack already has of the agent, whose belief takes observations in order
  if ((last_track_stamp_[i] && track.stamp <= *last_track_stamp_[i]) ||
      (last_observed_[i] && track.stamp < *last_observed_[i])) {
    return counts.Drop(DropReason::kOutOfOrder);
  }
  last_track_stamp_[i] = track.stamp;
  any_track_ = true;
  // the stack's observation: its speed is the track's velocity's magnitude (it moves forward)
  pending_tracks_[i] = planner::AgentObservation{track.stamp, track.x, track.y,
                                                 std::hypot(track.vx, track.vy), track.heading};
  ++counts.accepted;
}

void ExternalInputs::Amend(double now, planner::TickInput& in) {
  if (spec_.localisation) in.localisation = std::exchange(pending_fix_, std::nullopt);
  if (spec_.agents && !in.observations.empty()) {
    for (std::size_t i = 0; i < agents_.size() && i < in.observations.size(); ++i) {
      // an agent becomes real at its first timely track; from then on only its tracks count
      if (real_since_[i]) {
        in.observations[i] = std::exchange(pending_tracks_[i], std::nullopt);
      }
      if (in.observations[i]) last_observed_[i] = in.observations[i]->t;
    }
  }
  if (!stale_) stale_ = CheckStale(now);
}

std::optional<std::string> ExternalInputs::CheckStale(double now) const {
  // older than the age by more than the run clock's rounding (a sum of physics steps): a fix
  // exactly 0.5 s old at a tick is not yet stale
  constexpr double kClockRounding = 1e-6;
  const auto older = [&](double stamp, double age) { return now - stamp > age + kClockRounding; };
  const auto age_text = [](double age, double limit) {
    return FormatFixed(age) + " s (stale after " + FormatFixed(limit) + " s)";
  };
  const auto never = [&](const std::string& what, const std::string& source, const char* noun) {
    return what + " " + source + ": no " + noun + " in the first " +
           FormatFixed(spec_.start_timeout_s) + " s of the run (its start timeout)";
  };
  if (spec_.localisation) {
    if (!last_fix_stamp_) {
      if (now >= spec_.start_timeout_s) return never("localisation", *spec_.localisation, "fix");
    } else if (older(*last_fix_stamp_, spec_.localisation_stale_s)) {
      return "localisation " + *spec_.localisation + ": no fix for " +
             age_text(now - *last_fix_stamp_, spec_.localisation_stale_s);
    }
  }
  if (spec_.agents) {
    if (!any_track_ && now >= spec_.start_timeout_s) return never("agents", *spec_.agents, "track");
    for (std::size_t i = 0; i < agents_.size(); ++i) {
      if (!real_since_[i]) continue;
      // its last track taken; none yet (a lagging tracker's): the time it became real
      const double last = last_track_stamp_[i].value_or(*real_since_[i]);
      if (older(last, spec_.tracks_stale_s)) {
        return "agents " + *spec_.agents + ": no track of " + agents_[i] + " for " +
               age_text(now - last, spec_.tracks_stale_s);
      }
    }
  }
  return std::nullopt;
}

std::map<std::string, ExternalInputReport> ExternalInputs::Report() const {
  std::map<std::string, ExternalInputReport> r;
  if (spec_.localisation) r["localisation"] = {*spec_.localisation, localisation_counts_};
  if (spec_.agents) r["agents"] = {*spec_.agents, agents_counts_};
  return r;
}

}  // namespace ddp::twin
