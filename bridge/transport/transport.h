#pragma once

/// @file
/// A byte stream to a motor controller: an in-memory pipe in the twin, a pseudo-terminal to
/// rehearse, the serial device on the car. Nothing above it knows which.

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace ddp::bridge {

/// A transport that cannot be opened (names the device and the reason).
class TransportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Whether a transport still carries bytes, and if not why (naming the device). Once a
/// transport has failed it stays failed: a device that went away is not trusted again.
struct TransportStatus {
  bool ok = true;
  std::string error;
};

/// A bidirectional, non-blocking byte stream. Faults after opening are reported through the
/// return values and status(), never thrown: a control loop must be able to react to them.
class Transport {
 public:
  Transport() = default;
  Transport(const Transport&) = delete;
  Transport& operator=(const Transport&) = delete;
  virtual ~Transport() = default;

  /// Writes every byte; false if it fails (status() says why). Still tried after a read fault,
  /// so a stop can get out over a half-broken device; waits at most the transport's write
  /// timeout for room in a full output buffer.
  virtual bool Write(std::span<const std::uint8_t> bytes) = 0;

  /// Appends every byte available now to `out` without waiting; false if the transport has
  /// failed or fails now (status() says why; bytes read before the fault are still appended).
  virtual bool Read(std::vector<std::uint8_t>& out) = 0;

  /// Waits up to `timeout` s until bytes can be read or the transport fails; true if so. For
  /// loops that would otherwise spin (start-up against a real device, tests over a pty).
  virtual bool WaitReadable(double timeout) = 0;

  virtual const TransportStatus& status() const = 0;

  /// What the transport is connected to, for messages ("serial /dev/ttyACM0").
  virtual const std::string& name() const = 0;
};

}  // namespace ddp::bridge
