#include "twin/calibrate/calibrate_command.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <vector>

#include "bridge/core/step_response.h"
#include "planner/io/cli_numbers.h"
#include "twin/calibrate/calibration_block.h"
#include "twin/calibrate/calibration_run.h"
#include "twin/car/car_config.h"
#include "twin/car/car_link.h"
#include "twin/io/input_error.h"
#include "twin/io/model_paths.h"
#include "twin/io/number_format.h"
#include "twin/io/output_files.h"

namespace ddp::twin {
namespace {

// Two levels in turn must differ by this much (m/s): well above the wheel speed's ripple and
// bridge::kMinStepSpeed, so that every step can be fitted.
constexpr double kMinLevelChange = 0.05;
constexpr double kMaxRepeats = 50;
// s: a hold must take the longest latency car.yaml allows (0.5 s) and the rise after it
constexpr double kMinHold = 1.0;
constexpr double kMaxHold = 10.0;
constexpr double kMinPollHz = 20.0;  // a VESC over USB answers GET_VALUES far faster
constexpr double kMaxPollHz = 1000.0;
constexpr double kMaxEmulatedLatency = 0.5;  // car.yaml's range for actuation_latency_s

// The number `text` of `option`, in [lo, hi]; else "--option text: must be a number in ...".
double NumberIn(const std::string& option, const std::string& text, double lo, double hi,
                const std::string& unit) {
  const std::optional<double> v = planner::ParseFiniteDouble(text);
  if (!v || *v < lo || *v > hi) {
    throw InputError(option + (text.empty() ? "" : " " + text) + ": must be a number in [" +
                     FormatGeneral(lo) + ", " + FormatGeneral(hi) + "]" +
                     (unit.empty() ? "" : " " + unit));
  }
  return *v;
}

std::vector<std::string> SplitCommas(const std::string& text) {
  std::vector<std::string> out;
  std::size_t from = 0;
  for (;;) {
    const std::size_t comma = text.find(',', from);
    out.push_back(text.substr(from, comma == std::string::npos ? comma : comma - from));
    if (comma == std::string::npos) return out;
    from = comma + 1;
  }
}

CalibrationPlan ParsePlan(const CalibrateRequest& r) {
  CalibrationPlan plan;
  plan.max_speed =
      NumberIn("--max-speed", r.max_speed, kMinCalibrationSpeed, kMaxCalibrationSpeed, "m/s");
  const double repeats = NumberIn("--repeats", r.repeats, 1.0, kMaxRepeats, "");
  if (repeats != std::floor(repeats)) {
    throw InputError("--repeats " + r.repeats + ": must be a whole number");
  }
  plan.repeats = static_cast<int>(repeats);
  plan.hold_s = NumberIn("--hold", r.hold, kMinHold, kMaxHold, "s");
  plan.settle_s = 2.0 * plan.hold_s;  // the launch from rest: the first step starts settled
  plan.poll_hz = NumberIn("--poll-hz", r.poll_hz, kMinPollHz, kMaxPollHz, "Hz");
  plan.levels.clear();
  for (const std::string& level : SplitCommas(r.steps)) {
    const std::optional<double> v = planner::ParseFiniteDouble(level);
    if (!v || *v < kMinCalibrationSpeed || *v > plan.max_speed) {
      throw InputError("--steps " + r.steps + ": each level must be a speed in [" +
                       FormatGeneral(kMinCalibrationSpeed) + ", " + FormatGeneral(plan.max_speed) +
                       "] m/s (forward, at most --max-speed), got '" + level + "'");
    }
    plan.levels.push_back(*v);
  }
  if (plan.levels.size() < 2) {
    throw InputError("--steps " + r.steps + ": needs two levels or more (V1,V2,...)");
  }
  const std::vector<double> sequence = plan.Sequence();
  for (std::size_t i = 1; i < sequence.size(); ++i) {
    if (std::abs(sequence[i] - sequence[i - 1]) < kMinLevelChange) {
      throw InputError("--steps " + r.steps + ": levels in turn (the last and the first too, " +
                       "when repeated) must differ by " + FormatGeneral(kMinLevelChange) +
                       " m/s or more");
    }
  }
  return plan;
}

// The options of the emulated VESC: only with an emulator (there is nothing to set on a car).
VescEmulatorOptions ParseEmulator(const CalibrateRequest& r, const BridgeSpec& bridge) {
  VescEmulatorOptions o;
  if (!r.vesc_latency.empty()) {
    if (bridge.real_car()) throw InputError("--vesc-latency: only with --bridge pty (emulated)");
    o.actuation_latency = NumberIn("--vesc-latency", r.vesc_latency, 0.0, kMaxEmulatedLatency, "s");
  }
  if (!r.vesc_firmware.empty()) {
    if (bridge.real_car()) throw InputError("--vesc-firmware: only with --bridge pty (emulated)");
    o.release = ParseVescRelease(r.vesc_firmware);
    if (!o.release) {
      throw InputError("--vesc-firmware " + r.vesc_firmware +
                       ": must be a VESC firmware release of 3.60 to 7.00, as 6.05");
    }
  }
  return o;
}

// The safety question, on the terminal: true for y or yes. Without a terminal to ask on, the
// answer must come as --yes.
bool ConfirmedOnTerminal(std::ostream& err) {
  if (isatty(STDIN_FILENO) == 0) {
    throw InputError(
        "--yes: not given, and stdin is not a terminal to ask on: with the car on a stand "
        "(wheels off the ground), give --yes");
  }
  err << "wheels off the ground? [y/N] " << std::flush;
  std::string answer;
  std::getline(std::cin, answer);
  return answer == "y" || answer == "Y" || answer == "yes" || answer == "YES";
}

void PrintSteps(const CalibrationResult& r, std::ostream& err) {
  err << "step  from -> to (m/s)  latency (s)  time constant (s)  overshoot  rms (m/s)\n";
  for (std::size_t i = 0; i < r.steps.size(); ++i) {
    const auto& f = r.responses[i];
    err << std::to_string(i + 1) << (i + 1 < 10 ? "     " : "    ")
        << FormatFixed(r.steps[i].initial, 3) << " -> "
        << (f ? FormatFixed(f->final_speed, 3) : std::string("?")) << "      ";
    if (!f) {
      err << "not fitted: the wheel did not follow the step\n";
      continue;
    }
    err << FormatFixed(f->latency_s, 4) << "       " << FormatFixed(f->time_constant_s, 4)
        << "             " << FormatFixed(f->overshoot, 3) << "      "
        << FormatFixed(f->rms_residual, 4) << "\n";
  }
}

std::string SpreadText(const bridge::Spread& s, int decimals) {
  return FormatFixed(s.mean, decimals) + " ± " + FormatFixed(s.stddev, decimals) + " (" +
         FormatFixed(s.min, decimals) + " to " + FormatFixed(s.max, decimals) + ")";
}

}  // namespace

CalibrateOutcome RunCalibrateCommand(const CalibrateRequest& request,
                                     const std::function<std::optional<std::string>()>& stop,
                                     std::ostream& out, std::ostream& err) {
  if (request.bridge.empty()) {
    throw InputError("--bridge: required: serial:DEVICE (the car's VESC) or pty (the emulator)");
  }
  CalibrationOptions options;
  options.bridge = BridgeSpec::Parse(request.bridge);
  options.plan = ParsePlan(request);
  options.vesc = ParseEmulator(request, options.bridge);
  options.stop = stop;
  const std::filesystem::path models = ModelsDir();
  OutputFiles outputs;
  if (!request.out.empty()) {
    outputs.Add("--out", request.out);
    // never onto what the command reads: a calibration lands beside car.yaml, pasted by hand
    outputs.AddInput("the car file", models / "car.yaml");
    outputs.AddInput("the car model", models / "car.xml");
    outputs.AddInput("the scene file", ScenePath(models, "street"));
  }
  const CarConfig car = LoadCarConfig(models / "car.yaml");
  if (!request.yes && !ConfirmedOnTerminal(err)) {
    err << "twin: not confirmed: nothing was sent to the car\n";
    return {1, false};
  }
  outputs.Begin();  // a folder that cannot be written fails here, before the car moves

  const CalibrationResult r = RunCalibration(car, models, options);
  PrintSteps(r, err);
  const std::string steps_done = std::to_string(r.steps.size()) + " of " +
                                 std::to_string(options.plan.Sequence().size() - 1) + " steps";
  if (r.ended_early) {
    const bool signalled = stop && stop() == r.ended_early;
    const bool controller = r.controller_stop != bridge::ControllerStop::kNone;
    err << "twin: "
        << (signalled    ? ""
            : controller ? "the controller stopped the car: "
                         : "link to the car lost: ")
        << *r.ended_early << " after " << steps_done << " (brake commanded); nothing written\n";
    return {signalled ? 1 : controller ? 5 : 3, signalled};
  }
  std::vector<bridge::StepResponse> fits;
  for (const auto& f : r.responses) {
    if (!f) {
      err << "twin: a step could not be fitted (is the motor connected and the speed loop on?); "
          << "nothing written\n";
      return {1, false};
    }
    fits.push_back(*f);
  }
  const bridge::StepResponseSummary s = bridge::Summarise(fits);
  err << "latency        " << SpreadText(s.latency_s, 4) << " s\n"
      << "time constant  " << SpreadText(s.time_constant_s, 4) << " s\n"
      << "overshoot      " << SpreadText(s.overshoot, 3) << "\n";
  std::string block;
  try {
    block = CalibrationBlock(
        car, s,
        "twin calibrate --bridge " + options.bridge.ToString() + ": " + steps_done + ", levels " +
            request.steps + " m/s held " + FormatGeneral(options.plan.hold_s) + " s, polled at " +
            FormatGeneral(options.plan.poll_hz) + " Hz; controller FW " + r.firmware);
  } catch (const std::invalid_argument& e) {
    err << "twin: " << e.what() << "; nothing written\n";
    return {1, false};
  }
  if (request.out.empty()) {
    out << block;
  } else {
    outputs.Stream("--out") << block;
    outputs.Commit();
    err << "calibration block written to " << request.out << "\n";
  }
  return {0, false};
}

}  // namespace ddp::twin
