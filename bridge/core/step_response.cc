#include "bridge/core/step_response.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

namespace ddp::bridge {
namespace {

constexpr std::size_t kMinSamples = 8;
constexpr int kGridPoints = 41;  // per axis, each pass
constexpr int kRefinements = 4;
constexpr double kMinTimeConstant = 1e-4;  // s: below a 10 kHz controller's own period

// The model's speed at `dt` after the step (first order plus dead time).
double Model(double dt, double theta, double tau, double v0, double gain) {
  if (dt <= theta) return v0;
  return v0 + gain * (1.0 - std::exp(-(dt - theta) / tau));
}

double SquaredError(const SpeedStep& step, double theta, double tau, double v0, double gain) {
  double sse = 0.0;
  for (const Odometry& s : step.samples) {
    const double e = s.speed - Model(s.stamp - step.t_step, theta, tau, v0, gain);
    sse += e * e;
  }
  return sse;
}

Spread SpreadOf(std::span<const StepResponse> responses, double StepResponse::*field) {
  Spread s;
  s.min = std::numeric_limits<double>::infinity();
  s.max = -s.min;
  for (const StepResponse& r : responses) {
    s.mean += r.*field;
    s.min = std::min(s.min, r.*field);
    s.max = std::max(s.max, r.*field);
  }
  const auto n = static_cast<double>(responses.size());
  s.mean /= n;
  if (responses.size() > 1) {
    double ss = 0.0;
    for (const StepResponse& r : responses) ss += (r.*field - s.mean) * (r.*field - s.mean);
    s.stddev = std::sqrt(ss / (n - 1.0));
  }
  return s;
}

}  // namespace

std::optional<StepResponse> FitStepResponse(const SpeedStep& step) {
  const std::vector<Odometry>& samples = step.samples;
  if (samples.size() < kMinSamples) return std::nullopt;
  for (std::size_t i = 1; i < samples.size(); ++i) {
    if (!(samples[i].stamp > samples[i - 1].stamp)) return std::nullopt;
  }
  const double span = samples.back().stamp - step.t_step;
  if (!(span > 0.0)) return std::nullopt;
  // the new level: the hold's last quarter, where the response has settled
  const double settled_from = samples.back().stamp - span / 4.0;
  double sum = 0.0;
  int n = 0;
  for (const Odometry& s : samples) {
    if (s.stamp >= settled_from) {
      sum += s.speed;
      ++n;
    }
  }
  StepResponse r;
  r.initial = step.initial;
  r.final_speed = sum / n;
  const double gain = r.final_speed - r.initial;
  if (!(std::abs(gain) >= kMinStepSpeed)) return std::nullopt;

  // First order plus dead time by least squares on the whole step response (Åström &
  // Hägglund, "PID Controllers: Theory, Design, and Tuning", 2nd ed. 1995, §2.7: the FOPDT
  // model from a step test). The gain is the measured one, so the fit has two parameters;
  // an exhaustive grid refined around its best cell finds the global minimum of this smooth
  // two-dimensional error without a starting guess, and the same samples give the same fit.
  double theta_lo = 0.0, theta_hi = span / 2.0;
  double tau_lo = kMinTimeConstant, tau_hi = span / 2.0;
  double best_theta = 0.0, best_tau = tau_hi;
  for (int pass = 0; pass <= kRefinements; ++pass) {
    const double dtheta = (theta_hi - theta_lo) / (kGridPoints - 1);
    const double dtau = (tau_hi - tau_lo) / (kGridPoints - 1);
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < kGridPoints; ++i) {
      for (int j = 0; j < kGridPoints; ++j) {
        const double theta = theta_lo + i * dtheta;
        const double tau = tau_lo + j * dtau;
        const double e = SquaredError(step, theta, tau, r.initial, gain);
        if (e < best) {
          best = e;
          best_theta = theta;
          best_tau = tau;
        }
      }
    }
    // the next pass: two cells either side of the best, within the first pass's bounds
    theta_lo = std::max(0.0, best_theta - 2.0 * dtheta);
    theta_hi = std::min(span / 2.0, best_theta + 2.0 * dtheta);
    tau_lo = std::max(kMinTimeConstant, best_tau - 2.0 * dtau);
    tau_hi = std::min(span / 2.0, best_tau + 2.0 * dtau);
  }
  r.latency_s = best_theta;
  r.time_constant_s = best_tau;
  r.rms_residual = std::sqrt(SquaredError(step, best_theta, best_tau, r.initial, gain) /
                             static_cast<double>(samples.size()));
  // overshoot: the farthest sample past the new level, in the step's direction
  double past = 0.0;
  for (const Odometry& s : samples) {
    past = std::max(past, (s.speed - r.final_speed) / gain);
  }
  r.overshoot = past;
  return r;
}

StepResponseSummary Summarise(std::span<const StepResponse> responses) {
  if (responses.empty()) throw std::invalid_argument("Summarise: no step responses");
  StepResponseSummary s;
  s.steps = static_cast<int>(responses.size());
  s.latency_s = SpreadOf(responses, &StepResponse::latency_s);
  s.time_constant_s = SpreadOf(responses, &StepResponse::time_constant_s);
  s.overshoot = SpreadOf(responses, &StepResponse::overshoot);
  return s;
}

}  // namespace ddp::bridge
