#include "planner/stack/stack_rates.h"

#include <cmath>
#include <stdexcept>

namespace ddp::planner {

std::optional<int> WholePeriods(double ratio) {
  const int n = static_cast<int>(std::lround(ratio));
  if (n < 1 || std::abs(ratio - n) > 1e-6) return std::nullopt;
  return n;
}

int TicksPerPlan(const StackRates& rates) {
  const std::optional<int> n = WholePeriods(rates.track_rate_hz / rates.plan_rate_hz);
  if (!(rates.plan_rate_hz > 0.0) || !(rates.track_rate_hz > 0.0) || !n) {
    throw std::invalid_argument("stack plan_rate_hz must divide track_rate_hz");
  }
  return *n;
}

}  // namespace ddp::planner
