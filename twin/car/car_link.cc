#include "twin/car/car_link.h"

#include <chrono>
#include <thread>

namespace ddp::twin {

BridgeSpec BridgeSpec::Parse(const std::string& text) {
  BridgeSpec s;
  if (text == "memory") return s;
  if (text == "pty") {
    s.kind = Kind::kPty;
    return s;
  }
  if (text.rfind("serial:", 0) == 0 && text.size() > 7) {
    s.kind = Kind::kSerial;
    s.device = text.substr(7);
    return s;
  }
  throw InputError("--bridge " + text + ": expected memory, pty or serial:DEVICE");
}

std::string BridgeSpec::ToString() const {
  switch (kind) {
    case Kind::kMemory:
      return "memory";
    case Kind::kPty:
      return "pty";
    case Kind::kSerial:
      return "serial:" + device;
  }
  return "unknown";
}

CarLink::CarLink(const BridgeSpec& spec, const CarConfig& car, World& world,
                 bridge::VescLink::Clock clock, const VescEmulatorOptions& emulator,
                 std::optional<double> poll_period)
    : spec_(spec), world_(world), clock_(std::move(clock)) {
  bridge::VescLinkOptions lo;
  if (poll_period) lo.poll_period = *poll_period;
  lo.erpm_at_rest = car.calibration.speed_to_erpm_offset;
  // odometry replies beyond what this car can do are rejected (bridge/link/vesc_link.h)
  bridge::BoundRepliesFor(car.calibration, lo);
  bridge::Transport* car_end = nullptr;
  try {
    switch (spec.kind) {
      case BridgeSpec::Kind::kMemory:
        pipe_ = std::make_unique<bridge::MemoryPipe>();
        car_end = &pipe_->a();
        emulator_end_ = &pipe_->b();
        break;
      case BridgeSpec::Kind::kPty:
        pty_ = std::make_unique<bridge::PtyTransport>();
        serial_ = std::make_unique<bridge::SerialTransport>(pty_->slave_path());
        car_end = serial_.get();
        emulator_end_ = pty_.get();
        break;
      case BridgeSpec::Kind::kSerial:
        serial_ = std::make_unique<bridge::SerialTransport>(spec.device);
        car_end = serial_.get();
        break;
    }
  } catch (const bridge::TransportError& e) {
    throw BridgeSetupError("--bridge " + spec.ToString() + ": " + e.what());
  }
  if (emulator_end_ != nullptr) {
    emulator_ = std::make_unique<VescEmulator>(car, *emulator_end_, world, emulator);
  }
  tap_ = std::make_unique<bridge::TransportTap>(*car_end);
  link_ = std::make_unique<bridge::VescLink>(*tap_, clock_, lo);
  bridge_ = std::make_unique<bridge::ActuatorBridge>(car.calibration, *link_);
  if (emulator_) world_.SetController([this](double now) { StepEmulator(now); });
}

CarLink::~CarLink() {
  if (emulator_) world_.SetController(nullptr);
}

void CarLink::Connect() {
  // lock-step: the emulator answers within the same instant; a real controller has the
  // link's connect deadline (1 s) of its own clock
  for (int i = 0; i < 2000; ++i) {
    if (emulator_) {
      if (pty_) emulator_end_->WaitReadable(0.01);
      emulator_->Apply(clock_());
      if (pty_) serial_->WaitReadable(0.01);
    } else {
      serial_->WaitReadable(0.005);
    }
    const bridge::LinkStatus& s = link_->Service();
    if (s.state == bridge::LinkState::kReady) return;
    if (s.state != bridge::LinkState::kStarting) {
      throw BridgeSetupError("--bridge " + spec_.ToString() + ": " + s.reason);
    }
    // in memory it answers at once or never; over a pty within a second of wall time
    if (emulator_ && i > (pty_ ? 100 : 10)) break;
  }
  throw BridgeSetupError("--bridge " + spec_.ToString() +
                         ": the controller does not answer FW_VERSION");
}

void CarLink::StepEmulator(double now) {
  // a pty delivers asynchronously (the kernel's flip buffer): give the frames a moment
  if (pty_ && sent_) emulator_end_->WaitReadable(0.005);
  sent_ = false;
  emulator_->Apply(now);
}

std::optional<bridge::DriveCommand> CarLink::Tick(const Decide& decide) {
  // the 50 Hz GET_VALUES poll goes out now and, as a VESC answers within a millisecond or
  // two, the reply is read in the same tick: odometry describes the car at this tick
  link_->Service();
  if (emulator_) {
    if (pty_) emulator_end_->WaitReadable(0.005);
    emulator_->Apply(clock_());
  }
  if (serial_) serial_->WaitReadable(emulator_ ? 0.005 : 0.002);
  const std::optional<bridge::DriveCommand> command = decide(bridge_->ReadOdometry());
  if (!command) return std::nullopt;
  bridge_->Send(*command);
  sent_ = true;
  return command;
}

}  // namespace ddp::twin
