#pragma once

/// @file
/// An agent's occupancy of the ego path over time, in the ST (arc length–time) plane.

#include <optional>
#include <string>
#include <vector>

namespace ddp::planner {

/// One sample of an obstacle band: at time t the agent blocks arc lengths (s_lo, s_hi).
struct BandSample {
  double t = 0.0;
  double s_lo = 0.0;
  double s_hi = 0.0;
};

/// Arc-length interval blocked at one instant.
struct SInterval {
  double lo = 0.0;
  double hi = 0.0;
};

/// The part of the ego path an agent blocks over time (FORMATS.md §1), already in terms
/// of the ego's reference point. A rectangle {t0, t1, s_lo, s_hi} is the band of two equal
/// samples. Linear between samples; absent before the first and after the last sample.
/// Invariants (established by the parser or the geometry code): samples non-empty, t
/// strictly increasing (a single sample is an instant), s_lo <= s_hi.
struct StObstacle {
  std::string agent;
  std::vector<BandSample> samples;

  /// The rectangle t ∈ [t0, t1], s ∈ (s_lo, s_hi).
  static StObstacle Rectangle(std::string agent, double t0, double t1, double s_lo, double s_hi);

  /// Blocked interval at time t, or nothing when t lies outside [t_first, t_last].
  /// Times within 1e-9 s of the span's ends count as inside (steps land on k·dt).
  std::optional<SInterval> BlockedAt(double t) const;

  double t_begin() const { return samples.front().t; }
  double t_end() const { return samples.back().t; }
};

/// One joint future of every agent: its probability and the obstacles it puts on the path.
struct Future {
  std::string name;
  double probability = 1.0;
  std::vector<StObstacle> obstacles;
};

}  // namespace ddp::planner
