#pragma once

/// @file
/// The speed loop's response to one commanded speed step, from the wheel speeds a motor
/// controller reports (VESC GET_VALUES ERPM through the car's calibration): the dead time
/// before the speed starts to move (the command-to-motion latency), the time constant of the
/// rise after it and the overshoot past the new level; and their mean and spread over
/// repeated steps. Pure arithmetic on samples: `twin calibrate` feeds it from the bridge, its
/// unit test from synthetic responses of known latency and lag.

#include <optional>
#include <span>
#include <vector>

#include "bridge/core/drive_command.h"

namespace ddp::bridge {

/// A step in the commanded speed and what the car did after it.
struct SpeedStep {
  double t_step = 0.0;  ///< s, when the new command went out
  /// The speed held before the step (m/s): the mean of the last samples of the hold before.
  double initial = 0.0;
  /// The wheel odometry from t_step to the end of the hold at the new command, in time order
  /// (its stamp and speed: GET_VALUES ERPM through the calibration).
  std::vector<Odometry> samples;
};

/// The first-order-plus-dead-time model of one step, v(t) = v0 for t < t_step + θ and
/// v0 + (v1 − v0)(1 − exp(−(t − t_step − θ) / τ)) after, with the overshoot measured.
struct StepResponse {
  double latency_s = 0.0;        ///< θ: command to the start of motion
  double time_constant_s = 0.0;  ///< τ: the rise's time constant after θ
  /// Largest excursion past the final level, as a fraction of the step (0: none).
  double overshoot = 0.0;
  double initial = 0.0;       ///< v0, m/s
  double final_speed = 0.0;   ///< v1, m/s: the mean of the hold's last quarter
  double rms_residual = 0.0;  ///< m/s, of the fit over the samples
};

/// The smallest step (m/s, |v1 − v0|) a response is fitted to: below it the wheel speed's
/// own ripple is the step.
inline constexpr double kMinStepSpeed = 0.02;

/// Fits the model to `step`: v1 is the mean of the samples in the last quarter of the hold,
/// then θ and τ minimise the squared error over every sample (a coarse grid refined four
/// times around its best cell; deterministic). Nothing when there are fewer than 8 samples,
/// their times do not increase, or the step is below kMinStepSpeed.
std::optional<StepResponse> FitStepResponse(const SpeedStep& step);

/// A quantity over repeated steps.
struct Spread {
  double mean = 0.0;
  double stddev = 0.0;  ///< sample standard deviation (n − 1); 0 for one step
  double min = 0.0;
  double max = 0.0;
};

/// The mean and spread of θ, τ and the overshoot over `responses` (at least one).
struct StepResponseSummary {
  int steps = 0;
  Spread latency_s;
  Spread time_constant_s;
  Spread overshoot;
};

/// Summarises the responses; std::invalid_argument when there are none.
StepResponseSummary Summarise(std::span<const StepResponse> responses);

}  // namespace ddp::bridge
