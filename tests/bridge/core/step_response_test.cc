#include "bridge/core/step_response.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ddp::bridge {
namespace {

// A step from v0 to v1 at t_step, sampled every `period` for `hold` s, as a first order plus
// dead time response (latency theta, time constant tau) with a damped ring of relative
// amplitude `ring` (0: none) and a deterministic ripple of `ripple` m/s.
SpeedStep Synthetic(double v0, double v1, double theta, double tau, double period, double hold,
                    double ring = 0.0, double ripple = 0.0) {
  SpeedStep s;
  s.t_step = 2.0;
  s.initial = v0;
  // the first sample falls between polls, as a real poll's reply does
  for (double t = s.t_step + period / 3.0; t <= s.t_step + hold; t += period) {
    const double dt = t - s.t_step - theta;
    double v = v0;
    if (dt > 0) {
      v = v0 + (v1 - v0) * (1.0 - std::exp(-dt / tau));
      v += ring * (v1 - v0) * std::exp(-dt / (3.0 * tau)) * std::sin(dt / tau);
    }
    v += ripple * std::sin(t * 377.0);
    s.samples.push_back({.stamp = t, .speed = v});
  }
  return s;
}

TEST(StepResponseTest, RecoversTheLatencyAndLagOfAFirstOrderPlusDeadTimeStep) {
  for (const double theta : {0.0, 0.03, 0.08, 0.15}) {
    for (const double tau : {0.01, 0.05, 0.2}) {
      const auto r = FitStepResponse(Synthetic(0.5, 0.75, theta, tau, 0.01, 1.5));
      ASSERT_TRUE(r.has_value()) << theta << " " << tau;
      EXPECT_NEAR(r->latency_s, theta, 1e-3) << "tau " << tau;
      EXPECT_NEAR(r->time_constant_s, tau, 0.02 * tau + 1e-3) << "theta " << theta;
      EXPECT_NEAR(r->final_speed, 0.75, 1e-3);
      EXPECT_DOUBLE_EQ(r->initial, 0.5);
      // the hold's last quarter is within 0.5 % of the level even for the slowest loop
      EXPECT_LT(r->overshoot, 0.005);
      EXPECT_LT(r->rms_residual, 1e-3);
    }
  }
}

TEST(StepResponseTest, DownStepsAndSlowPollsAreFittedToo) {
  // a step down, polled at 50 Hz (fewer samples on the rise than the time constant has ms)
  const auto r = FitStepResponse(Synthetic(0.75, 0.5, 0.08, 0.05, 0.02, 1.0));
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->latency_s, 0.08, 0.004);
  EXPECT_NEAR(r->time_constant_s, 0.05, 0.004);
  EXPECT_NEAR(r->final_speed, 0.5, 1e-3);
}

TEST(StepResponseTest, MeasuresTheOvershootOfARingingLoop) {
  const SpeedStep step = Synthetic(0.5, 1.0, 0.05, 0.05, 0.005, 1.0, 1.0);
  double peak = 0.0;
  for (const Odometry& s : step.samples) peak = std::max(peak, s.speed);
  const auto ringing = FitStepResponse(step);
  ASSERT_TRUE(ringing.has_value());
  EXPECT_GT(ringing->overshoot, 0.3);
  EXPECT_NEAR(ringing->overshoot, (peak - 1.0) / 0.5, 0.005);
  EXPECT_NEAR(ringing->latency_s, 0.05, 0.02);  // the model is first order: close, not exact
}

TEST(StepResponseTest, RippleOnTheSpeedKeepsTheEstimateNearTheTruth) {
  const auto r = FitStepResponse(Synthetic(0.5, 0.75, 0.08, 0.05, 0.01, 1.0, 0.0, 0.005));
  ASSERT_TRUE(r.has_value());
  EXPECT_NEAR(r->latency_s, 0.08, 0.008);
  EXPECT_NEAR(r->time_constant_s, 0.05, 0.005);
  EXPECT_GT(r->rms_residual, 0.001);
}

TEST(StepResponseTest, RefusesWhatCannotBeFitted) {
  SpeedStep few = Synthetic(0.5, 0.75, 0.08, 0.05, 0.2, 1.0);  // 5 samples
  EXPECT_FALSE(FitStepResponse(few).has_value());
  // no step: the wheels did not follow the command
  EXPECT_FALSE(FitStepResponse(Synthetic(0.5, 0.505, 0.08, 0.05, 0.01, 1.0)).has_value());
  SpeedStep backwards = Synthetic(0.5, 0.75, 0.08, 0.05, 0.01, 1.0);
  backwards.samples[3].stamp = backwards.samples[2].stamp;  // times must increase
  EXPECT_FALSE(FitStepResponse(backwards).has_value());
}

TEST(StepResponseTest, SummarisesMeanAndSpreadOverSteps) {
  std::vector<StepResponse> rs(3);
  rs[0].latency_s = 0.08;
  rs[1].latency_s = 0.09;
  rs[2].latency_s = 0.10;
  for (StepResponse& r : rs) r.time_constant_s = 0.05;
  rs[2].overshoot = 0.3;
  const StepResponseSummary s = Summarise(rs);
  EXPECT_EQ(s.steps, 3);
  EXPECT_NEAR(s.latency_s.mean, 0.09, 1e-12);
  EXPECT_NEAR(s.latency_s.stddev, 0.01, 1e-12);
  EXPECT_DOUBLE_EQ(s.latency_s.min, 0.08);
  EXPECT_DOUBLE_EQ(s.latency_s.max, 0.10);
  EXPECT_NEAR(s.time_constant_s.stddev, 0.0, 1e-15);
  EXPECT_NEAR(s.overshoot.mean, 0.1, 1e-12);
  EXPECT_EQ(Summarise(std::span(rs).first(1)).latency_s.stddev, 0.0);
  EXPECT_THROW(Summarise({}), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::bridge
