#pragma once

/// @file
/// The clocks of the car's loop, defined once for the stack and for whoever runs it (the
/// twin's episode, the car): the planning rate, the tracking rate (one AutonomyStack::Tick
/// per tracking tick) and the planning horizon, with the one check that one clock is a whole
/// number of periods of another.

#include <optional>

namespace ddp::planner {

/// `x` rounded half away from zero, as std::lround (which is not constexpr); 0 for a value
/// that is not finite or does not fit a long (where std::lround's result is unspecified).
constexpr long RoundHalfAwayFromZero(double x) {
  if (!(x > -9.2e18 && x < 9.2e18)) return 0;
  const auto n = static_cast<long>(x);  // toward zero; x − n is exact
  const double fraction = x - static_cast<double>(n);
  if (fraction >= 0.5) return n + 1;
  if (fraction <= -0.5) return n - 1;
  return n;
}

/// The loop's rates and horizon (the paper replans at 10 Hz over a 5 s horizon).
struct StackRates {
  double plan_rate_hz = 10.0;   ///< planning cycles per second
  double track_rate_hz = 50.0;  ///< tracking ticks per second (one AutonomyStack::Tick each)
  double horizon_s = 5.0;       ///< planning horizon (s)

  /// Steps of the planning horizon: horizon_s · plan_rate_hz, rounded (the default: 50).
  constexpr long HorizonSteps() const { return RoundHalfAwayFromZero(horizon_s * plan_rate_hz); }
};

/// `ratio` (one clock's period over a faster one's) when it is a whole number of periods
/// ≥ 1, to within 1e-6; nothing otherwise (the one "must divide" check of the loop's clocks).
std::optional<int> WholePeriods(double ratio);

/// Tracking ticks per planning cycle (the default: 5). Throws std::invalid_argument unless
/// both rates are positive and the planning rate divides the tracking rate.
int TicksPerPlan(const StackRates& rates);

}  // namespace ddp::planner
