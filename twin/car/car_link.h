#pragma once

/// @file
/// The episode's link to the car, chosen by `--bridge`: VESC frames through the codec always.
///   memory       — a lock-step in-memory pipe to the twin's VESC emulator (the default);
///   pty          — the same emulator behind a real pseudo-terminal, the car's serial code
///                  path end to end (rehearsal);
///   serial:PATH  — the real car's VESC on a serial device; the twin then only mirrors the
///                  car's estimated pose among virtual agents.
/// It owns the transports, the bridge::VescLink, the bridge::ActuatorBridge the stack's
/// commands go out through and, for memory and pty, the emulator, which it sets as the world's
/// controller: the emulator steps with the physics, so a tick is one call (Tick).

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "bridge/core/drive_command.h"
#include "bridge/link/actuator_bridge.h"
#include "bridge/link/vesc_link.h"
#include "bridge/transport/memory_pipe.h"
#include "bridge/transport/pty_transport.h"
#include "bridge/transport/serial_transport.h"
#include "bridge/transport/transport_tap.h"
#include "twin/car/car_config.h"
#include "twin/car/vesc_emulator.h"
#include "twin/io/input_error.h"
#include "twin/world/world.h"

namespace ddp::twin {

/// A parsed `--bridge` value.
struct BridgeSpec {
  enum class Kind { kMemory, kPty, kSerial };
  Kind kind = Kind::kMemory;
  std::string device;  ///< serial: the device path

  /// "memory", "pty" or "serial:PATH"; InputError("--bridge X: ...") otherwise.
  static BridgeSpec Parse(const std::string& text);
  /// As Parse reads it back.
  std::string ToString() const;
  bool real_car() const { return kind == Kind::kSerial; }
};

/// The link could not be set up: a device that cannot be opened, or a controller that does
/// not answer FW_VERSION (a bad --bridge, in the CLI's terms: exit 2).
class BridgeSetupError : public InputError {
 public:
  using InputError::InputError;
};

class CarLink final {
 public:
  /// Opens the transports and the link; `clock` is the link's time (sim time in lock-step,
  /// a steady clock with --realtime). For memory and pty the emulator drives `world`, as its
  /// controller (World::SetController) until the link goes. Throws BridgeSetupError,
  /// std::invalid_argument for a bad calibration. `poll_period` (s): the GET_VALUES poll's
  /// period, unset the link's 50 Hz (`twin calibrate` polls faster to time a step).
  CarLink(const BridgeSpec& spec, const CarConfig& car, World& world, bridge::VescLink::Clock clock,
          const VescEmulatorOptions& emulator = {},
          std::optional<double> poll_period = std::nullopt);
  ~CarLink();
  CarLink(const CarLink&) = delete;
  CarLink& operator=(const CarLink&) = delete;

  /// FW_VERSION handshake: services both ends until the link is ready (lock-step: the
  /// emulator answers at once; a real controller within the link's connect deadline).
  /// Throws BridgeSetupError naming --bridge when it does not answer.
  void Connect();

  /// Turns a tick's odometry (if a sample arrived) into its command, or nothing to send none.
  using Decide =
      std::function<std::optional<bridge::DriveCommand>(const std::optional<bridge::Odometry>&)>;
  /// One tracking tick of the car, the episode's one call: the link's poll goes out and the
  /// car answers it (the emulator at once; over a pty or a serial line within a few ms of
  /// wall time), so the odometry `decide` gets describes the car now; the command it returns
  /// goes out (the emulator acts on it at the next physics step). Returns that command.
  /// Throws bridge::LinkLostError once the link is down.
  std::optional<bridge::DriveCommand> Tick(const Decide& decide);

  /// Ends the drive now (a stop signal): the link goes down with `reason`, as a lost link
  /// does, so a ready controller gets SET_CURRENT_BRAKE; later Ticks throw LinkLostError.
  /// The emulator reads the brake at the next physics step (over a pty, waiting for it).
  void Stop(const std::string& reason) {
    link_->Stop(reason);
    sent_ = true;
  }

  /// Shows every byte the link writes to and reads from the controller (`--record`); empty
  /// clears it. The bytes pass through unchanged either way.
  void SetFrameTap(bridge::TransportTap::Observer observer) {
    tap_->SetObserver(std::move(observer));
  }

  bridge::VescLink& link() { return *link_; }
  VescEmulator* emulator() { return emulator_.get(); }
  const BridgeSpec& spec() const { return spec_; }

 private:
  // the world's controller: the emulator's physics step (over a pty, after a send, it first
  // waits for the frames)
  void StepEmulator(double now);

  BridgeSpec spec_;
  World& world_;
  bridge::VescLink::Clock clock_;
  std::unique_ptr<bridge::MemoryPipe> pipe_;
  std::unique_ptr<bridge::PtyTransport> pty_;        // the emulator's end (pty master)
  std::unique_ptr<bridge::SerialTransport> serial_;  // the car's end (device or pty slave)
  std::unique_ptr<bridge::TransportTap> tap_;        // the car's end as the link sees it
  std::unique_ptr<bridge::VescLink> link_;
  std::unique_ptr<bridge::ActuatorBridge> bridge_;
  std::unique_ptr<VescEmulator> emulator_;
  bridge::Transport* emulator_end_ = nullptr;
  bool sent_ = false;
};

}  // namespace ddp::twin
