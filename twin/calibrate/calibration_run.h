#pragma once

/// @file
/// `twin calibrate`'s drive: with the car on a stand, speed steps and holds through the
/// bridge (VESC frames over the car's link), the wheel speed sampled from GET_VALUES (ERPM
/// through the car's calibration), and per step the command-to-motion latency and the speed
/// loop's time constant and overshoot (bridge/core/step_response). Against the twin's own
/// emulator (--bridge pty or memory) the "stand" is the car driving straight on the empty
/// street scene, lock-step on simulated time: the dead time is the controller's whatever the
/// load, and the speed loop turns the car's own mass, so the lag measured is the model's
/// (models/car.xml: kv 75 N/(m/s) on 3.8 kg, 0.05 s). Every way out brakes the car.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "bridge/core/actuator_link.h"
#include "bridge/core/step_response.h"
#include "twin/car/car_config.h"
#include "twin/car/car_link.h"
#include "twin/car/vesc_emulator.h"

namespace ddp::twin {

/// The fastest level `--max-speed` may allow (m/s): a wheel spinning in the air at this
/// speed is at 380 rpm on a 0.05 m wheel, far below anything that throws a tyre.
inline constexpr double kMaxCalibrationSpeed = 2.0;
/// The slowest level (m/s): below it the link's stand-still dead band brakes the motor
/// (VescLinkOptions::brake_below_erpm, about 0.05 m/s) and odometry reads zero.
inline constexpr double kMinCalibrationSpeed = 0.1;

/// What is commanded: the levels in turn, `repeats` times over; each change is one step.
struct CalibrationPlan {
  std::vector<double> levels = {0.5, 0.75};  ///< m/s, forward, each in [min, max_speed]
  int repeats = 4;                           ///< times through the levels
  double hold_s = 1.0;                       ///< s each level is held (a step's window)
  double settle_s = 2.0;   ///< s the first level is held from rest (not a step: a launch)
  double poll_hz = 100.0;  ///< GET_VALUES polls (and commands) per second
  double max_speed = 1.0;  ///< m/s no level may exceed
  /// The levels one after the other over all repeats (the first, from rest, included).
  std::vector<double> Sequence() const;
};

/// How the calibration runs.
struct CalibrationOptions {
  BridgeSpec bridge;
  CalibrationPlan plan;
  VescEmulatorOptions vesc;  ///< the emulated VESC (pty, memory): latency, firmware
  /// Asked before each tick: a reason ends the drive there (a stop signal), braking.
  std::function<std::optional<std::string>()> stop;
  /// Called before each tick with the link and the time (tests: a fault injected mid-run).
  std::function<void(CarLink&, double)> on_tick;
  /// Called once on every way out, after the brake went out and, with an emulator, after it
  /// read the frames (tests: what the emulator received).
  std::function<void(CarLink&)> on_end;
};

/// What the drive measured.
struct CalibrationResult {
  std::vector<bridge::SpeedStep> steps;  ///< every complete step, in order
  /// Per step, its fit; nothing where it could not be fitted (the wheel did not follow).
  std::vector<std::optional<bridge::StepResponse>> responses;
  /// Why the drive ended before its plan did (a stop signal, a lost link), if it did.
  std::optional<std::string> ended_early;
  bridge::ControllerStop controller_stop = bridge::ControllerStop::kNone;
  std::string firmware;   ///< the controller's FW_VERSION, as "6.05 (hw 60)"
  double duration_s = 0;  ///< s of the link's clock, first command to the brake
};

/// Connects (BridgeSetupError for a link that cannot be opened or does not answer), drives
/// the plan and brakes: at its end, on a stop, on a lost link, and on an exception (then
/// rethrown). Lock-step on simulated time with an emulator; paced by a steady clock on a
/// serial device.
CalibrationResult RunCalibration(const CarConfig& car, const std::filesystem::path& models_dir,
                                 const CalibrationOptions& options);

}  // namespace ddp::twin
