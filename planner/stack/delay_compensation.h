#pragma once

/// @file
/// Delay compensation (README "Latency and the fail-safe stop"; Autoware's controllers do the
/// same): a speed command takes `latency` seconds to act, so each planning cycle plans from
/// the state the car will be in when its first command acts, the estimate rolled forward
/// through the commands already sent and still in flight. The stack keeps those commands in a
/// queue with their send times.

#include <deque>

#include "planner/core/limits.h"  // Limits, EgoState (the ego along its path: s, v, a)
#include "planner/geometry/speed_profile.h"

namespace ddp::planner {

/// A speed command as sent: its send time t and the speed v (m/s) it asks for, a knot of the
/// commanded speed over time.
using SentCommand = SpeedKnot;

/// The commands sent within the last `latency` seconds (oldest first), and the one before
/// them, which is the command in force now.
class CommandQueue final {
 public:
  /// Throws std::invalid_argument unless latency is finite and ≥ 0.
  explicit CommandQueue(double latency);

  /// Records a command sent at time t (times must not decrease) and forgets the commands
  /// whose successor has already acted by then.
  void Push(const SentCommand& command);

  /// The command acting at time t: the newest sent at or before t − latency (nothing when
  /// every command is younger: the car then keeps the speed it has).
  const SentCommand* ActingAt(double t) const;

  double latency() const { return latency_; }
  const std::deque<SentCommand>& commands() const { return commands_; }

 private:
  double latency_;
  std::deque<SentCommand> commands_;
};

/// The state at now + latency from the estimate at now: in steps of at most `dt`, the speed
/// moves toward the command acting then (CommandQueue::ActingAt), as fast as the limits let
/// it (a_min ≤ dv/dt ≤ a_max, the speed never below 0), and s integrates it (trapezoid: the
/// speed is linear within a step). The returned a is the last step's dv/dt. With no latency
/// the estimate comes back unchanged (a = 0). Throws std::invalid_argument unless dt > 0.
EgoState RollThroughCommands(const EgoState& now_state, double now, const CommandQueue& queue,
                             const Limits& limits, double dt);

}  // namespace ddp::planner
