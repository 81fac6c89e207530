#pragma once

/// @file
/// The moment an episode's futures were told apart: the first planning cycle whose reveal
/// time is 0 after one that was still uncertain (two or more futures, the reveal ahead). The
/// clips' "reveal" key frame (twin/clip/clip_session) and the report's speed at the reveal
/// (twin/report/report_case) both come from it.

#include <optional>

#include "planner/stack/autonomy_stack.h"

namespace ddp::twin {

/// Watches one episode's stack, tick by tick (EpisodeOptions::on_stack).
class RevealDetector {
 public:
  /// What a tick was, for the reveal.
  enum class Tick {
    kOther,      ///< no planning cycle, a certain one before any uncertainty, or after the reveal
    kUncertain,  ///< a cycle before the reveal with two or more futures and the reveal ahead
    kReveal,     ///< the reveal: once per episode at most
  };

  /// Classifies the tick at run time t from the stack's watch after it.
  Tick Observe(const planner::StackWatch& watch, double t);

  /// Run time of the reveal, once it happened.
  std::optional<double> reveal_s() const { return reveal_s_; }

 private:
  bool uncertain_seen_ = false;
  std::optional<double> reveal_s_;
};

}  // namespace ddp::twin
