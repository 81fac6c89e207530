#include "twin/episode/reveal_detector.h"

namespace ddp::twin {

RevealDetector::Tick RevealDetector::Observe(const planner::StackWatch& w, double t) {
  if (!w.planned || reveal_s_) return Tick::kOther;
  const double reveal = w.problem.decision.reveal_time;
  if (w.problem.futures.size() > 1 && reveal > 0.0) {
    uncertain_seen_ = true;
    return Tick::kUncertain;
  }
  if (uncertain_seen_ && reveal <= 0.0) {
    reveal_s_ = t;
    return Tick::kReveal;
  }
  return Tick::kOther;
}

}  // namespace ddp::twin
