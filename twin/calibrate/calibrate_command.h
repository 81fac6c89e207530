#pragma once

/// @file
/// `twin calibrate --bridge serial:DEV|pty [--out FILE] [--yes] [--steps V,..] [--repeats N]
/// [--hold S] [--max-speed V] [--poll-hz F] [--vesc-latency S] [--vesc-firmware X.YY]`: with
/// the car on a stand, measures the command-to-motion latency and the speed loop's response
/// through the bridge (twin/calibrate/calibration_run) and writes car.yaml's calibration block
/// (twin/calibrate/calibration_block) to --out, or prints it. README, "Calibrating the car".

#include <functional>
#include <iosfwd>
#include <optional>
#include <string>

namespace ddp::twin {

/// The options as typed (validated by RunCalibrateCommand, each error naming its option).
struct CalibrateRequest {
  std::string bridge;              ///< serial:DEVICE, pty or memory (required)
  std::string out;                 ///< the YAML file to write; empty: print the block
  bool yes = false;                ///< the wheels are off the ground: no prompt
  std::string steps = "0.5,0.75";  ///< the speed levels (m/s), in turn
  std::string repeats = "4";       ///< times through the levels
  std::string hold = "1";          ///< s each level is held
  std::string max_speed = "1";     ///< m/s no level may exceed (at most 2)
  std::string poll_hz = "100";     ///< GET_VALUES polls per second
  std::string vesc_latency;        ///< the emulated VESC's latency (s); empty: the car's
  std::string vesc_firmware;       ///< the emulated VESC's release; empty: car.yaml's
};

/// How the command ended.
struct CalibrateOutcome {
  /// 0 measured and written; 1 a step could not be fitted or a measurement is outside
  /// car.yaml's range (nothing written); 3 the link was lost; 5 the controller stopped the
  /// car (3 and 5: braked, nothing written).
  int status = 0;
  /// A stop signal ended the drive (braked, nothing written): the CLI exits 128 + N.
  bool stopped = false;
};

/// Runs the command: options first (InputError naming the option: exit 2), then the prompt
/// "wheels off the ground? [y/N]" unless `yes` (stdin not a terminal: InputError), the
/// outputs' temporaries, the drive (`stop` asked every tick), the table of steps on `err`
/// and the block on `out` or into --out. Throws what the drive throws after braking.
CalibrateOutcome RunCalibrateCommand(const CalibrateRequest& request,
                                     const std::function<std::optional<std::string>()>& stop,
                                     std::ostream& out, std::ostream& err);

}  // namespace ddp::twin
