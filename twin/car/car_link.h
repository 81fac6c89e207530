#pragma once

/// @file
/// The episode's link to the car, chosen by `--bridge`: VESC frames through the codec always.
///   memory       — a lock-step in-memory pipe to the twin's VESC emulator (the default);
///   pty          — the same emulator behind a real pseudo-terminal, the car's serial code
///                  path end to end (rehearsal);
///   serial:PATH  — the real car's VESC on a serial device; the twin then only mirrors the
///                  car's estimated pose among virtual agents.
/// It owns the transports, the bridge::VescLink (the ActuatorLink the stack's bridge drives)
/// and, for memory and pty, the emulator; it does the start-up handshake (FW_VERSION).

#include <memory>
#include <string>

#include "bridge/memory_pipe.h"
#include "bridge/pty_transport.h"
#include "bridge/serial_transport.h"
#include "bridge/vesc_link.h"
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
  /// a steady clock with --realtime). For memory and pty the emulator drives `world`.
  /// Throws BridgeSetupError.
  CarLink(const BridgeSpec& spec, const CarConfig& car, World& world, bridge::VescLink::Clock clock,
          const VescEmulatorOptions& emulator = {});
  ~CarLink();
  CarLink(const CarLink&) = delete;
  CarLink& operator=(const CarLink&) = delete;

  /// FW_VERSION handshake: services both ends until the link is ready (lock-step: the
  /// emulator answers at once; a real controller within the link's connect deadline).
  /// Throws BridgeSetupError naming --bridge when it does not answer.
  void Connect();

  /// Before each physics step: the emulator's turn (nothing for a real car).
  void BeforePhysicsStep(double now);
  /// After the bridge sent a tick's frames (over a pty the emulator then waits for them).
  void AfterSend();
  /// Before reading odometry: the link's poll goes out and the emulator answers it (over a
  /// pty, waiting briefly for the kernel to deliver), so the tick reads fresh telemetry.
  void BeforeRead();

  bridge::VescLink& link() { return *link_; }
  VescEmulator* emulator() { return emulator_.get(); }
  const BridgeSpec& spec() const { return spec_; }

 private:
  BridgeSpec spec_;
  bridge::VescLink::Clock clock_;
  std::unique_ptr<bridge::MemoryPipe> pipe_;
  std::unique_ptr<bridge::PtyTransport> pty_;        // the emulator's end (pty master)
  std::unique_ptr<bridge::SerialTransport> serial_;  // the car's end (device or pty slave)
  std::unique_ptr<bridge::VescLink> link_;
  std::unique_ptr<VescEmulator> emulator_;
  bridge::Transport* emulator_end_ = nullptr;
  bool sent_ = false;
};

}  // namespace ddp::twin
