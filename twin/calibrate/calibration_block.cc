#include "twin/calibrate/calibration_block.h"

#include <array>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "twin/io/number_format.h"

namespace ddp::twin {
namespace {

// A mapping value as the file had it: the shortest text that reads back as the same double
// (4614.0 as "4614", -0.8355 as "-0.8355").
std::string Exact(double v) {
  std::array<char, 32> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return ec == std::errc() ? std::string(buffer.data(), end) : FormatGeneral(v, 17);
}

// A measurement: three significant digits, about what a fit of a 100 Hz poll resolves, and
// nothing below 10 µs (or 1e-5 of a step): a fit's rounding noise (2e-16) reads as 0.
std::string Measured(double v) { return FormatGeneral(std::round(v * 1e5) / 1e5, 3); }

double Checked(const char* key, double v, double hi) {
  if (!(v >= 0.0 && v <= hi)) {
    throw std::invalid_argument(std::string("the measured ") + key + " " + Measured(v) +
                                " lies outside car.yaml's range [0, " + FormatGeneral(hi) + "]");
  }
  return v;
}

}  // namespace

std::string CalibrationBlock(const CarConfig& car, const bridge::StepResponseSummary& summary,
                             const std::string& note) {
  namespace lim = car_limits;
  const CarCalibration& k = car.calibration;
  std::ostringstream y;
  y << "# " << note << "\n"
    << "calibration:\n"
    << "  speed_to_erpm_gain: " << Exact(k.speed_to_erpm_gain) << "\n"
    << "  speed_to_erpm_offset: " << Exact(k.speed_to_erpm_offset) << "\n"
    << "  steering_angle_to_servo_gain: " << Exact(k.steering_angle_to_servo_gain) << "\n"
    << "  steering_angle_to_servo_offset: " << Exact(k.steering_angle_to_servo_offset) << "\n"
    << "  servo_min: " << Exact(k.servo_min) << "\n"
    << "  servo_max: " << Exact(k.servo_max) << "\n"
    << "  erpm_limit: " << Exact(k.erpm_max) << "\n"
    << "  wheelbase: " << Exact(k.wheelbase) << "\n"
    << "  max_steering_angle: " << Exact(k.max_steering_angle) << "\n"
    << "  actuation_latency_s: "
    << Measured(Checked("actuation_latency_s", summary.latency_s.mean, 0.5)) << "\n"
    << "  actuation_latency_spread_s: "
    << Measured(Checked("actuation_latency_spread_s", summary.latency_s.stddev, 0.5)) << "\n"
    << "  speed_loop_time_constant_s: "
    << Measured(Checked("speed_loop_time_constant_s", summary.time_constant_s.mean,
                        lim::kMaxSpeedLoopTimeConstant))
    << "\n"
    << "  speed_loop_time_constant_spread_s: "
    << Measured(Checked("speed_loop_time_constant_spread_s", summary.time_constant_s.stddev,
                        lim::kMaxSpeedLoopTimeConstant))
    << "\n"
    << "  speed_loop_overshoot: "
    << Measured(
           Checked("speed_loop_overshoot", summary.overshoot.mean, lim::kMaxSpeedLoopOvershoot))
    << "\n"
    << "  speed_loop_overshoot_spread: "
    << Measured(Checked("speed_loop_overshoot_spread", summary.overshoot.stddev,
                        lim::kMaxSpeedLoopOvershoot))
    << "\n";
  return y.str();
}

}  // namespace ddp::twin
