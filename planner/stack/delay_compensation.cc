#include "planner/stack/delay_compensation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ddp::planner {

namespace {
// send time + latency is a sum of doubles: a command sent exactly one latency ago acts now
constexpr double kStampTol = 1e-9;
}  // namespace

CommandQueue::CommandQueue(double latency) : latency_(latency) {
  if (!(std::isfinite(latency) && latency >= 0.0)) {
    throw std::invalid_argument("stack actuation_latency must be finite and >= 0");
  }
}

void CommandQueue::Push(const SentCommand& command) {
  commands_.push_back(command);
  // the oldest is needed while its successor has not acted yet (it is in force until then)
  while (commands_.size() > 1 && commands_[1].t <= command.t - latency_ + kStampTol) {
    commands_.pop_front();
  }
}

const SentCommand* CommandQueue::ActingAt(double t) const {
  const SentCommand* acting = nullptr;
  for (const SentCommand& c : commands_) {
    if (c.t <= t - latency_ + kStampTol) acting = &c;
  }
  return acting;
}

EgoState RollThroughCommands(const EgoState& now_state, double now, const CommandQueue& queue,
                             const Limits& limits, double dt) {
  if (!(std::isfinite(dt) && dt > 0.0)) {
    throw std::invalid_argument("RollThroughCommands: dt must be positive");
  }
  EgoState x = now_state;
  const double end = now + queue.latency();
  double t = now;
  while (t < end - 1e-12) {
    const double h = std::min(dt, end - t);
    const SentCommand* acting = queue.ActingAt(t);
    const double target = acting ? std::max(acting->v, 0.0) : x.v;
    const double v_next =
        std::max(0.0, std::clamp(target, x.v + limits.a_min * h, x.v + limits.a_max * h));
    x.s += (x.v + v_next) / 2 * h;
    x.a = (v_next - x.v) / h;
    x.v = v_next;
    t += h;
  }
  return x;
}

}  // namespace ddp::planner
