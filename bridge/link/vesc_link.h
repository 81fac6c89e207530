#pragma once

/// @file
/// The ActuatorLink of the real car: VESC frames over a Transport (vesc-protocol.md). The same
/// bytes go to the twin's emulator through a MemoryPipe or a pty, and to the car's VESC
/// through its serial device.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <initializer_list>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "bridge/core/ackermann_calibration.h"
#include "bridge/core/actuator_link.h"
#include "bridge/transport/transport.h"
#include "bridge/vesc/vesc_commands.h"
#include "bridge/vesc/vesc_decoder.h"
#include "bridge/vesc/vesc_fw_version.h"
#include "bridge/vesc/vesc_values.h"

namespace ddp::bridge {

/// The link's timing and stopping behaviour. Times in seconds of the link's clock.
struct VescLinkOptions {
  double poll_period = 0.02;         ///< GET_VALUES (and start-up FW_VERSION) poll: 50 Hz
  double telemetry_deadline = 0.1;   ///< lost after this long without a GET_VALUES reply
  double connect_deadline = 1.0;     ///< failed to start without a FW_VERSION reply by then
  double brake_current = 20.0;       ///< A of SET_CURRENT_BRAKE, to stop and on loss
  double erpm_at_rest = 0.0;         ///< ERPM target meaning "stand still" (speed_to_erpm_offset)
  double brake_below_erpm = 250.0;   ///< |erpm − erpm_at_rest| below this brakes (≈ 0.05 m/s)
  double stale_command_after = 0.1;  ///< without SendTargets for this long the link brakes
  double stop_hold = 1.0;            ///< after a loss, brake this long, then SET_CURRENT 0
  std::size_t telemetry_capacity = 256;  ///< unread samples kept (oldest dropped beyond)
  /// A GET_VALUES reply with |erpm − erpm_at_rest| above this is impossible, so rejected (the
  /// default: kReplySpeedFactor × the F1TENTH ERPM limit 23250; BoundRepliesFor sets a car's).
  double max_reply_erpm = 3.0 * 23250.0;
  /// ERPM per second between a reply and the last one accepted, above which it is rejected
  /// (the default: kReplyAcceleration in the F1TENTH 4614 ERPM per m/s).
  double max_reply_erpm_rate = 250.0 * 4614.0;
  /// This many rejected replies in a row are a link fault (kLost): 5 polls, 0.1 s at 50 Hz,
  /// the telemetry deadline's time.
  std::size_t max_rejected_in_a_row = 5;
};

/// A believable wheel speed is at most this many times the car's top speed (its calibration's
/// ERPM limit): above anything the car, or the twin starting it at twice its top speed, reaches.
inline constexpr double kReplySpeedFactor = 3.0;
/// A believable wheel speed changes by at most this (m/s²) between replies: a stop from top
/// speed within one 20 ms poll (≈ 250 m/s², a crash) passes; a reply of ERPM 2³¹ − 1 does not.
inline constexpr double kReplyAcceleration = 250.0;

/// Sets the reply bounds of `options` for a car: kReplySpeedFactor × the larger of its ERPM
/// limits (from speed_to_erpm_offset), kReplyAcceleration in its ERPM per m/s.
void BoundRepliesFor(const AckermannCalibration& calibration, VescLinkOptions& options);

/// Thrown by SendTargets and PollTelemetry once the link is down; carries the status.
class LinkLostError : public std::runtime_error {
 public:
  explicit LinkLostError(LinkStatus status);
  const LinkStatus& status() const { return status_; }

 private:
  LinkStatus status_;
};

/// VESC link over a transport; single-threaded, never blocks, time from the caller's clock.
///
/// Every call first services the link (Service()): reads and decodes replies, sends the
/// 50 Hz poll, checks deadlines. Start-up: FW_VERSION is polled until a reply selects the
/// GET_VALUES layout (then kReady), or the connect deadline passes, or the version has no
/// known layout (kFailedToStart; nothing but FW_VERSION requests was written). While starting,
/// targets are held, not sent: nothing drives a device that has not said it is a VESC.
/// Ready: each SendTargets writes the drive command (SET_RPM, or SET_CURRENT_BRAKE for a
/// target at rest) and SET_SERVO_POS, which feeds the firmware's command timeout (SET_SERVO_POS
/// alone does not, and the firmware's timeout coasts, so the link commands stops itself).
/// Loss (kLost): no GET_VALUES reply within telemetry_deadline, or a transport fault. The link
/// then writes SET_CURRENT_BRAKE unless a write just failed, drops unread telemetry,
/// and, if still serviced, writes SET_CURRENT 0 after stop_hold (the firmware's own timeout
/// releases the brake after its timeout_msec anyway). A down link stays down.
/// Impossible replies: a GET_VALUES reply beyond max_reply_erpm, or changing faster than
/// max_reply_erpm_rate from the last one accepted, is rejected (counted, never telemetry) but
/// still shows the controller is alive; max_rejected_in_a_row in a row are a loss (kLost).
/// Firmware: any release whose GET_VALUES layout is known (FW 3.60–7.00, ValuesLayoutFor);
/// replies are read by their length. The controller's own stop (the status byte of FW 5.03+)
/// takes the link down as a loss does, with LinkStatus::controller_stop saying which: the kill
/// switch at once; the command timeout once the link has been driving for telemetry_deadline
/// (a VESC idle since boot reports its timeout fired before the first command reaches it).
/// Fault codes are accepted, whatever their value, and counted (fault_replies()).
class VescLink final : public ActuatorLink {
 public:
  /// Seconds, never decreasing (lock-step: simulated time; on the car: a steady clock).
  using Clock = std::function<double()>;

  /// Validates the options (std::invalid_argument naming the field) and starts: the first
  /// FW_VERSION request goes out now. The transport must outlive the link.
  VescLink(Transport& transport, Clock clock, const VescLinkOptions& options = {});
  /// Writes SET_CURRENT_BRAKE if ready, so a link that goes out of scope leaves the car
  /// braking (released by the firmware's timeout), never driving.
  ~VescLink() override;

  /// Ready: writes the drive and servo frames for `targets`. Starting: holds them. Down:
  /// throws LinkLostError. std::invalid_argument for non-finite targets or ERPM beyond int32.
  void SendTargets(const ActuatorTargets& targets) override;
  /// The oldest unread GET_VALUES sample; throws LinkLostError when the link is down (a down
  /// link has no fresh telemetry, and a stale sample must not look fresh).
  std::optional<MotorTelemetry> PollTelemetry() override;
  LinkStatus Status() const override { return status_; }

  /// Services the link now (see the class comment) and returns its status. Never throws for
  /// link faults: call it to wait for kReady, or to keep a lost link's stop sequence going.
  const LinkStatus& Service();

  /// Takes the link down now as a loss does, with `reason` as the status' reason: a ready link
  /// writes SET_CURRENT_BRAKE (and, if still serviced, releases it after stop_hold); a
  /// starting one fails to start, having driven nothing. For an owner that ends the run (a
  /// stop signal). A link already down stays as it was.
  void Stop(const std::string& reason);

  /// What the controller said it is, once ready.
  const std::optional<VescFwVersion>& firmware() const { return firmware_; }
  const VescDecoderCounters& decoder_counters() const { return decoder_.counters(); }
  /// Replies that were malformed, unexpected (FW_VERSION when ready) or of another id.
  std::uint64_t ignored_replies() const { return ignored_replies_; }
  /// FW_VERSION and GET_VALUES requests written (against replies: how lossy the link is).
  std::uint64_t polls_sent() const { return polls_sent_; }
  /// Samples dropped because the owner did not read them in time.
  std::uint64_t dropped_telemetry() const { return dropped_telemetry_; }
  /// GET_VALUES replies rejected as impossible (beyond the reply bounds of the options).
  std::uint64_t rejected_replies() const { return rejected_replies_; }
  /// GET_VALUES replies that carried a fault code, by code (VescFaultText names one).
  const std::map<std::uint8_t, std::uint64_t>& fault_replies() const { return fault_replies_; }

 private:
  bool Down() const;
  // `writable`: false after a write fault, when writing the stop is pointless
  void GoDown(LinkState state, std::string reason, bool writable = true);
  void HandleReply(std::span<const std::uint8_t> payload);
  // the controller's stop its status byte reports, if the link is to heed it now
  ControllerStop StopReported(const VescValues& values) const;
  // whether a GET_VALUES reply's ERPM is within the reply bounds (speed, then rate)
  bool Believable(double erpm) const;
  bool Emit(std::initializer_list<VescCommand> commands);

  Transport& transport_;
  Clock clock_;
  VescLinkOptions options_;
  VescDecoder decoder_;
  LinkStatus status_{LinkState::kStarting, {}, ControllerStop::kNone};
  std::optional<VescFwVersion> firmware_;
  double now_ = 0.0;
  double started_ = 0.0;
  double next_poll_ = 0.0;
  double last_reply_ = 0.0;
  double last_send_ = 0.0;
  std::optional<double> driving_since_;  // when the first drive (or brake) frame went out
  double next_stale_brake_ = 0.0;
  double lost_at_ = 0.0;
  bool stop_written_ = false;
  bool released_ = false;
  double servo_sent_ = 0.5;
  std::deque<MotorTelemetry> telemetry_;
  std::uint64_t polls_sent_ = 0;
  std::uint64_t ignored_replies_ = 0;
  std::uint64_t dropped_telemetry_ = 0;
  std::uint64_t rejected_replies_ = 0;
  std::size_t rejected_in_a_row_ = 0;
  std::map<std::uint8_t, std::uint64_t> fault_replies_;
  std::optional<MotorTelemetry> accepted_;  // the last reply accepted: the rate's reference
  std::vector<std::uint8_t> rx_;
  std::vector<std::uint8_t> tx_;
};

}  // namespace ddp::bridge
