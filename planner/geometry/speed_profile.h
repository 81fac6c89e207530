#pragma once

/// @file
/// Speed of a scripted or hypothesised agent as a function of time (FORMATS.md §3): a
/// constant, or [[t, v], ...] linear between samples and held constant outside them.

#include <utility>
#include <vector>

namespace ddp::planner {

/// One (time, speed) knot.
struct SpeedKnot {
  double t = 0.0;
  double v = 0.0;
};

/// Piecewise-linear speed over time with its exact integral (distance travelled).
class SpeedProfile final {
 public:
  /// Constant speed v ≥ 0.
  static SpeedProfile Constant(double v);
  /// Knots with strictly increasing t and v ≥ 0; throws std::invalid_argument otherwise.
  static SpeedProfile Piecewise(std::vector<SpeedKnot> knots);

  /// Speed at time t.
  double SpeedAt(double t) const;
  /// Distance travelled from time t0 to t1 (t1 ≥ t0), integrating the profile exactly.
  double Distance(double t0, double t1) const;
  const std::vector<SpeedKnot>& knots() const { return knots_; }

 private:
  explicit SpeedProfile(std::vector<SpeedKnot> knots) : knots_(std::move(knots)) {}
  double DistanceFromZero(double t) const;  // ∫_{t_0 of first knot or 0}^{t} v
  std::vector<SpeedKnot> knots_;
};

}  // namespace ddp::planner
