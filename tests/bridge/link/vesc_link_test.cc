#include "bridge/link/vesc_link.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "bridge/link/actuator_bridge.h"
#include "bridge/transport/memory_pipe.h"
#include "bridge/transport/pty_transport.h"
#include "bridge/transport/serial_transport.h"
#include "bridge/vesc/vesc_firmware_model.h"
#include "bridge/vesc/vesc_frame.h"
#include "tests/bridge/vesc/vesc_test_util.h"

namespace ddp::bridge {
namespace {

using Bytes = std::vector<std::uint8_t>;
using testing::Hex;

constexpr double kTick = 0.02;  // the twin's and the car's 50 Hz control rate

// What reached the controller's end, decoded (without servicing the model).
std::vector<Bytes> Drain(Transport& end, VescDecoder& decoder) {
  Bytes raw;
  end.Read(raw);
  return decoder.Feed(raw, 0.0);
}

// A lock-step car and VESC over a memory pipe, on a fake clock.
struct Rig {
  explicit Rig(const VescLinkOptions& options = {})
      : link(std::make_unique<VescLink>(
            pipe.a(), [this] { return now; }, options)) {}

  // one control tick: the link sends, the VESC answers, the link reads
  void Tick(const ActuatorTargets& targets) {
    now += kTick;
    link->SendTargets(targets);
    vesc.Service(now);
    while (std::optional<MotorTelemetry> t = link->PollTelemetry()) samples.push_back(*t);
  }
  void Connect() {
    vesc.Service(now);
    ASSERT_EQ(link->Service().state, LinkState::kReady);
  }

  double now = 100.0;
  MemoryPipe pipe;
  VescFirmwareModel vesc{pipe.b()};
  std::unique_ptr<VescLink> link;
  std::vector<MotorTelemetry> samples;
};

TEST(VescLinkTest, StartsWhenTheVescAnswersFwVersion) {
  Rig rig;
  EXPECT_EQ(rig.link->Status().state, LinkState::kStarting);
  // the first request (02 01 00 00 00 03) is out before the constructor returns
  EXPECT_EQ(rig.pipe.pending_for_b(), 6u);
  rig.Connect();
  ASSERT_TRUE(rig.link->firmware().has_value());
  EXPECT_EQ(rig.link->firmware()->major, 5);
  EXPECT_EQ(rig.link->firmware()->minor, 2);
  // the first GET_VALUES goes out as soon as the version is known
  EXPECT_EQ(rig.pipe.pending_for_b(), 6u);
}

TEST(VescLinkTest, HoldsTargetsUntilTheVescHasIdentifiedItself) {
  MemoryPipe pipe;
  double now = 0.0;
  VescLink link(pipe.a(), [&now] { return now; });
  for (int i = 0; i < 10; ++i) {
    now += kTick;
    link.SendTargets({5000.0, 0.7});
  }
  VescDecoder seen;
  const std::vector<Bytes> sent = Drain(pipe.b(), seen);
  EXPECT_EQ(sent.size(), 11u);  // FW_VERSION polled at 50 Hz, nothing else
  for (const Bytes& p : sent) EXPECT_EQ(EncodeVescFrame(p), Hex("02 01 00 00 00 03"));
}

TEST(VescLinkTest, FailsToStartWithoutAnAnswer) {
  MemoryPipe pipe;
  double now = 0.0;
  VescLink link(pipe.a(), [&now] { return now; });
  for (int i = 1; i <= 50; ++i) {  // up to the deadline, exactly
    now = i * kTick;
    ASSERT_NE(link.Service().state, LinkState::kFailedToStart) << now;
  }
  now = 51 * kTick;
  const LinkStatus& s = link.Service();
  EXPECT_EQ(s.state, LinkState::kFailedToStart);
  EXPECT_EQ(s.reason, "memory pipe a: no FW_VERSION reply within 1.000 s (is it a VESC?)");
  EXPECT_THROW(link.SendTargets({}), LinkLostError);
  EXPECT_THROW(link.PollTelemetry(), LinkLostError);
}

TEST(VescLinkTest, AnUnsupportedFirmwareIsAClearStartError) {
  MemoryPipe pipe;
  double now = 0.0;
  VescLink link(pipe.a(), [&now] { return now; });
  VescFwVersion v;
  v.major = 7;
  v.minor = 1;
  pipe.b().Write(EncodeVescFrame(EncodeFwVersionReply(v)));
  const LinkStatus& s = link.Service();
  EXPECT_EQ(s.state, LinkState::kFailedToStart);
  EXPECT_NE(s.reason.find("memory pipe a: VESC firmware 7.01"), std::string::npos) << s.reason;
  try {
    link.SendTargets({});
    FAIL();
  } catch (const LinkLostError& e) {
    EXPECT_EQ(e.status().state, LinkState::kFailedToStart);
    EXPECT_EQ(e.what(), s.reason);
  }
}

// The link against a controller played by hand: the test writes its replies.
struct HandRig {
  void Reply(const Bytes& payload) { pipe.b().Write(EncodeVescFrame(payload)); }
  // a GET_VALUES reply of the 5.03+ layout with `status`
  void ReplyValues(std::uint8_t status, std::uint8_t fault = 0, std::int32_t erpm = 4614) {
    VescValues v;
    v.erpm = erpm;
    v.fault_code = fault;
    v.status = status;
    Reply(EncodeValuesReply(v, VescValuesLayout::kFw5_03));
  }
  // one control tick: targets out, then the controller's reply read
  void Tick(std::uint8_t status, std::uint8_t fault = 0) {
    now += kTick;
    link.SendTargets({4614.0, 0.5});
    ReplyValues(status, fault);
    link.Service();
  }
  // what the controller received, decoded
  std::vector<Bytes> Sent() { return Drain(pipe.b(), seen); }

  MemoryPipe pipe;
  double now = 0.0;
  VescLink link{pipe.a(), [this] { return now; }};
  VescDecoder seen;
};

// vesc-protocol.md's test frames of 5.03 and 6.05: the link starts on either FW_VERSION and
// reads the 74-byte GET_VALUES, whose timeout bit does not count before it drove
TEST(VescLinkTest, StartsOnThe503And605FramesAndReadsThe74ByteValues) {
  for (const auto& [frame, release] : {std::pair{testing::kFwVersion503Frame, VescRelease{5, 3}},
                                       std::pair{testing::kFwVersion605Frame, VescRelease{6, 5}}}) {
    HandRig rig;
    rig.pipe.b().Write(Hex(frame));
    ASSERT_EQ(rig.link.Service().state, LinkState::kReady) << rig.link.Status().reason;
    EXPECT_EQ(rig.link.firmware()->release(), release);
    rig.pipe.b().Write(Hex(testing::kGetValues74Frame));  // status 1: command timeout
    const std::optional<MotorTelemetry> t = rig.link.PollTelemetry();
    ASSERT_TRUE(t.has_value());
    EXPECT_EQ(t->erpm, 5000.0);
    EXPECT_EQ(t->tachometer, 1234);
    EXPECT_EQ(t->input_voltage, 16.8);
    EXPECT_EQ(rig.link.Status().state, LinkState::kReady) << "an idle VESC's timeout is no stop";
  }
}

TEST(VescLinkTest, ABetasPartialFwVersionAndLongerRepliesAreAccepted) {
  HandRig rig;
  VescFwVersion beta = FwVersionOfRelease({6, 6});
  beta.test_version = 3;
  Bytes partial = EncodeFwVersionReply(beta);
  partial.resize(25);  // two of 5.03's three flags
  rig.Reply(partial);
  ASSERT_EQ(rig.link.Service().state, LinkState::kReady) << rig.link.Status().reason;
  EXPECT_EQ(rig.link.firmware()->test_version, 3);
  VescValues v;
  v.erpm = 777;
  v.status = 0;
  Bytes longer = EncodeValuesReply(v, VescValuesLayout::kFw5_03);
  longer.insert(longer.end(), 6, 0xAB);  // a later release's fields
  rig.Reply(longer);
  const std::optional<MotorTelemetry> t = rig.link.PollTelemetry();
  ASSERT_TRUE(t.has_value());
  EXPECT_EQ(t->erpm, 777.0);
  EXPECT_EQ(rig.link.ignored_replies(), 0u);
}

TEST(VescLinkTest, TheControllersCommandTimeoutEndsTheDriveOnceItDrives) {
  HandRig rig;
  rig.Reply(EncodeFwVersionReply(FwVersionOfRelease({6, 5})));
  ASSERT_EQ(rig.link.Service().state, LinkState::kReady);
  rig.ReplyValues(kVescStatusTimeout);  // idle since boot: not heeded
  rig.link.Service();
  ASSERT_EQ(rig.link.Status().state, LinkState::kReady);
  // within the telemetry deadline of the first drive frame a reply may still predate it
  for (int i = 0; i < 5; ++i) rig.Tick(kVescStatusTimeout);
  ASSERT_EQ(rig.link.Status().state, LinkState::kReady);
  rig.Tick(0);
  rig.Sent();
  rig.Tick(kVescStatusTimeout);  // the drive commands stopped reaching it
  const LinkStatus& s = rig.link.Status();
  EXPECT_EQ(s.state, LinkState::kLost);
  EXPECT_EQ(s.controller_stop, ControllerStop::kCommandTimeout);
  EXPECT_EQ(s.reason,
            "memory pipe a: the controller reports its command timeout fired (the drive "
            "commands do not reach it)");
  const std::vector<Bytes> sent = rig.Sent();
  ASSERT_FALSE(sent.empty());
  EXPECT_EQ(DecodeCommand(sent.back()), VescCommand{VescSetCurrentBrake{20.0}});  // the stop
  try {
    rig.link.SendTargets({4614.0, 0.5});
    FAIL();
  } catch (const LinkLostError& e) {
    EXPECT_EQ(e.status().controller_stop, ControllerStop::kCommandTimeout);
  }
}

TEST(VescLinkTest, TheControllersKillSwitchEndsTheDriveAtOnce) {
  HandRig rig;
  rig.Reply(EncodeFwVersionReply(FwVersionOfRelease({5, 3})));
  ASSERT_EQ(rig.link.Service().state, LinkState::kReady);
  rig.Tick(0);
  rig.Tick(kVescStatusKillSwitch);
  EXPECT_EQ(rig.link.Status().state, LinkState::kLost);
  EXPECT_EQ(rig.link.Status().controller_stop, ControllerStop::kKillSwitch);
  EXPECT_EQ(rig.link.Status().reason,
            "memory pipe a: the controller reports its kill switch active");
}

TEST(VescLinkTest, AStatusBytelessReplyAndAPlainLossStopNothingOfTheControllers) {
  HandRig rig;
  rig.Reply(EncodeFwVersionReply(FwVersionOfRelease({5, 2})));
  ASSERT_EQ(rig.link.Service().state, LinkState::kReady);
  for (int i = 0; i < 10; ++i) {
    rig.now += kTick;
    rig.link.SendTargets({4614.0, 0.5});
    rig.Reply(EncodeValuesReply({}, VescValuesLayout::kFw3_60));
  }
  ASSERT_EQ(rig.link.Service().state, LinkState::kReady);
  rig.now += 1.0;  // silence
  EXPECT_EQ(rig.link.Service().state, LinkState::kLost);
  EXPECT_EQ(rig.link.Status().controller_stop, ControllerStop::kNone);
}

TEST(VescLinkTest, UnknownFaultCodesAreAcceptedAndCounted) {
  HandRig rig;
  rig.Reply(EncodeFwVersionReply(FwVersionOfRelease({7, 0})));
  ASSERT_EQ(rig.link.Service().state, LinkState::kReady);
  rig.Tick(0, 3);
  rig.Tick(0, 200);  // defined by no release up to 7.00
  rig.Tick(0, 200);
  rig.Tick(0, 0);
  EXPECT_EQ(rig.link.Status().state, LinkState::kReady);
  std::vector<std::uint8_t> faults;
  while (const std::optional<MotorTelemetry> t = rig.link.PollTelemetry()) {
    faults.push_back(t->fault_code);
  }
  EXPECT_EQ(faults, (std::vector<std::uint8_t>{3, 200, 200, 0}));
  const std::map<std::uint8_t, std::uint64_t> expected = {{3, 1}, {200, 2}};
  EXPECT_EQ(rig.link.fault_replies(), expected);
}

TEST(VescLinkTest, EveryTickFeedsTheTimeoutAndTelemetryComesBackAt50Hz) {
  Rig rig;
  rig.Connect();
  VescValues values;
  for (int i = 0; i < 150; ++i) {  // 3 s, three times the firmware's timeout
    values.erpm = 4614 + i;
    values.tachometer = i;
    values.input_voltage = 11.1;
    rig.vesc.SetValues(values);
    rig.Tick({4614.9, 0.6});
    ASSERT_FALSE(rig.vesc.timed_out()) << i;
    ASSERT_EQ(rig.vesc.command(), (VescMotorCommand{VescControlMode::kRpm, 4614.0}));
    ASSERT_EQ(rig.vesc.servo(), static_cast<double>(600.0f / 1000.0f));
  }
  // one sample per poll: the one sent on connecting and one per tick, all answered at once
  ASSERT_EQ(rig.samples.size(), 151u);
  EXPECT_EQ(rig.link->polls_sent(), 152u);  // FW_VERSION and 151 GET_VALUES
  for (std::size_t i = 1; i < rig.samples.size(); ++i) {
    EXPECT_EQ(rig.samples[i].erpm, 4614.0 + (i - 1));
    EXPECT_EQ(rig.samples[i].tachometer, static_cast<int>(i - 1));
    EXPECT_DOUBLE_EQ(rig.samples[i].input_voltage, 11.1);
    EXPECT_EQ(rig.samples[i].servo, 0.6);  // the echo of what was sent
    EXPECT_GE(rig.samples[i].stamp, rig.samples[i - 1].stamp);
  }
  EXPECT_EQ(rig.link->Status().state, LinkState::kReady);
}

TEST(VescLinkTest, ATargetAtRestIsABrakeNotARpmLoop) {
  VescLinkOptions options;
  options.erpm_at_rest = 100.0;
  Rig rig(options);
  rig.Connect();
  rig.Tick({4000.0, 0.5});
  EXPECT_EQ(rig.vesc.command().mode, VescControlMode::kRpm);
  rig.Tick({300.0, 0.5});  // within 250 of the rest ERPM
  EXPECT_EQ(rig.vesc.command(), (VescMotorCommand{VescControlMode::kCurrentBrake, 20.0}));
  rig.Tick({-200.0, 0.5});
  EXPECT_EQ(rig.vesc.command(), (VescMotorCommand{VescControlMode::kRpm, -200.0}));
}

// The ERPM sign convention end to end: forward is forward whatever the motor's direction.
TEST(VescLinkTest, OdometryIsForwardPositiveForEitherMotorDirection) {
  for (const double gain : {4614.0, -4614.0}) {
    Rig rig;
    rig.Connect();
    AckermannCalibration calibration;
    calibration.speed_to_erpm_gain = gain;
    ActuatorBridge bridge(calibration, *rig.link);
    for (int i = 0; i < 10; ++i) {
      rig.now += kTick;
      bridge.Send({2.0, 0.0});
      VescValues v;
      v.erpm = static_cast<std::int32_t>(rig.vesc.command().value);  // a perfect motor
      rig.vesc.SetValues(v);
      rig.vesc.Service(rig.now);
      bridge.ReadOdometry();
    }
    EXPECT_EQ(rig.vesc.command().value, 2.0 * gain);
    ASSERT_TRUE(bridge.last_odometry().has_value());
    EXPECT_DOUBLE_EQ(bridge.last_odometry()->speed, 2.0) << "gain " << gain;
    EXPECT_GT(bridge.last_odometry()->x, 0.0);
  }
}

TEST(VescLinkTest, SilenceIsALostLinkWithAStopWithinTheDeadline) {
  Rig rig;
  rig.Connect();
  for (int i = 0; i < 20; ++i) rig.Tick({9000.0, 0.5});
  const double last_reply = rig.samples.back().stamp;
  // the VESC goes silent (and deaf): nobody services its end any more
  double lost_at = 0.0;
  for (int i = 0; i < 100 && lost_at == 0.0; ++i) {
    rig.now += kTick;
    try {
      rig.link->SendTargets({9000.0, 0.5});
      EXPECT_FALSE(rig.link->PollTelemetry().has_value());  // nothing stale, nothing new
    } catch (const LinkLostError& e) {
      lost_at = rig.now;
      EXPECT_EQ(e.status().state, LinkState::kLost);
    }
  }
  ASSERT_GT(lost_at, 0.0);
  EXPECT_GT(lost_at - last_reply, 0.1);                 // not before the deadline...
  EXPECT_LE(lost_at - last_reply, 0.1 + kTick + 1e-9);  // ...and at the first tick after it
  EXPECT_NE(rig.link->Status().reason.find("memory pipe a: no GET_VALUES reply for 0.1"),
            std::string::npos)
      << rig.link->Status().reason;
  EXPECT_THROW(rig.link->PollTelemetry(), LinkLostError);
  // the last thing written is the stop; the VESC applies everything in order when it wakes
  VescDecoder seen;
  const std::vector<Bytes> written = Drain(rig.pipe.b(), seen);
  ASSERT_FALSE(written.empty());
  EXPECT_EQ(written.back(), EncodeCommandPayload(VescSetCurrentBrake{20.0}));
  // held for stop_hold, then released
  rig.now += 0.99;
  rig.link->Service();
  EXPECT_TRUE(Drain(rig.pipe.b(), seen).empty());
  rig.now += 0.02;
  rig.link->Service();
  EXPECT_EQ(Drain(rig.pipe.b(), seen),
            std::vector<Bytes>{EncodeCommandPayload(VescSetCurrent{0.0})});
  rig.now += 5.0;
  rig.link->Service();
  EXPECT_TRUE(Drain(rig.pipe.b(), seen).empty());  // once
}

TEST(VescLinkTest, ATransportFaultIsALostLinkAtOnce) {
  Rig rig;
  rig.Connect();
  rig.Tick({9000.0, 0.5});
  rig.pipe.Break("cable pulled");
  rig.now += kTick;
  EXPECT_THROW(rig.link->SendTargets({9000.0, 0.5}), LinkLostError);
  EXPECT_EQ(rig.link->Status().state, LinkState::kLost);
  EXPECT_EQ(rig.link->Status().reason, "memory pipe a: cable pulled");
}

// A transport whose reads fail while writes still go through (a half-broken adapter).
class DeafTransport final : public Transport {
 public:
  explicit DeafTransport(Transport& inner) : inner_(inner) {}
  bool Write(std::span<const std::uint8_t> bytes) override { return inner_.Write(bytes); }
  bool Read(std::vector<std::uint8_t>& out) override {
    if (!deaf) return inner_.Read(out);
    status_ = {false, "deaf: read: Input/output error"};
    return false;
  }
  bool WaitReadable(double timeout) override { return inner_.WaitReadable(timeout); }
  const TransportStatus& status() const override { return deaf ? status_ : inner_.status(); }
  const std::string& name() const override { return inner_.name(); }
  bool deaf = false;

 private:
  Transport& inner_;
  TransportStatus status_;
};

TEST(VescLinkTest, AReadFaultStillWritesTheStopWhenWritesGoThrough) {
  MemoryPipe pipe;
  DeafTransport deaf(pipe.a());
  double now = 0.0;
  VescFirmwareModel vesc(pipe.b());
  VescLink link(deaf, [&now] { return now; });
  vesc.Service(now);
  ASSERT_EQ(link.Service().state, LinkState::kReady);
  now += kTick;
  link.SendTargets({9000.0, 0.5});
  vesc.Service(now);
  deaf.deaf = true;
  now += kTick;
  EXPECT_EQ(link.Service().state, LinkState::kLost);
  EXPECT_EQ(link.Status().reason, "deaf: read: Input/output error");
  VescDecoder seen;
  const std::vector<Bytes> written = Drain(pipe.b(), seen);
  ASSERT_FALSE(written.empty());
  EXPECT_EQ(written.back(), EncodeCommandPayload(VescSetCurrentBrake{20.0}));
}

TEST(VescLinkTest, AnOwnerThatStopsSendingGetsABrake) {
  Rig rig;
  rig.Connect();
  rig.Tick({9000.0, 0.5});
  for (int i = 0; i < 10; ++i) {  // 0.2 s of reading only
    rig.now += kTick;
    rig.vesc.Service(rig.now);
    while (rig.link->PollTelemetry()) {
    }
  }
  rig.vesc.Service(rig.now);
  EXPECT_EQ(rig.vesc.command(), (VescMotorCommand{VescControlMode::kCurrentBrake, 20.0}));
  EXPECT_EQ(rig.link->Status().state, LinkState::kReady);
}

TEST(VescLinkTest, GoingOutOfScopeLeavesTheCarBraking) {
  Rig rig;
  rig.Connect();
  rig.Tick({9000.0, 0.5});
  rig.link.reset();
  rig.vesc.Service(rig.now);
  EXPECT_EQ(rig.vesc.command(), (VescMotorCommand{VescControlMode::kCurrentBrake, 20.0}));
}

TEST(VescLinkTest, MalformedRepliesAreIgnoredAndDoNotCountAsFresh) {
  Rig rig;
  rig.Connect();
  Bytes short_values = EncodeValuesReply({}, VescValuesLayout::kFw3_60);
  short_values.resize(40);
  for (int i = 0; i < 10; ++i) {
    rig.now += kTick;
    rig.pipe.b().Write(EncodeVescFrame(short_values));
    try {
      rig.link->PollTelemetry();
    } catch (const LinkLostError&) {
      break;
    }
  }
  EXPECT_EQ(rig.link->Status().state, LinkState::kLost);
  EXPECT_GE(rig.link->ignored_replies(), 5u);
}

TEST(VescLinkTest, AFullTelemetryQueueDropsTheOldest) {
  VescLinkOptions options;
  options.telemetry_capacity = 2;
  Rig rig(options);
  rig.Connect();
  for (int i = 0; i < 4; ++i) {
    VescValues v;
    v.tachometer = i;
    rig.vesc.SetValues(v);
    rig.now += kTick;
    rig.link->SendTargets({9000.0, 0.5});
    rig.vesc.Service(rig.now);
    rig.link->Service();
  }
  EXPECT_EQ(rig.link->dropped_telemetry(), 3u);  // of 5: the connect poll's and 4 ticks'
  EXPECT_EQ(rig.link->PollTelemetry()->tachometer, 2);
  EXPECT_EQ(rig.link->PollTelemetry()->tachometer, 3);
}

// The car's telemetry through the bridge, one tick at a time: the VESC answers with `erpm`.
struct OdometryRig : Rig {
  std::optional<Odometry> Tick(std::int32_t erpm) {
    now += kTick;
    bridge.Send({1.0, 0.0});
    VescValues v;
    v.erpm = erpm;
    vesc.SetValues(v);
    vesc.Service(now);
    return bridge.ReadOdometry();
  }
  ActuatorBridge bridge{AckermannCalibration{}, *link};
};

constexpr std::int32_t kWildErpm = std::numeric_limits<std::int32_t>::max();  // ≈ 4.65e5 m/s

// Issue #18: one valid-CRC GET_VALUES reply of ERPM 2³¹ − 1 used to be integrated into the
// odometry (and end the run as a physics or input error); a reply beyond the car's speed, or
// one changing faster than the car can accelerate, is rejected and counted instead.
TEST(VescLinkTest, AnImpossibleReplyIsRejectedCountedAndNeverOdometry) {
  OdometryRig rig;
  rig.Connect();
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(rig.Tick(4614));  // 1 m/s
  const Odometry before = *rig.bridge.last_odometry();
  // beyond the speed bound; then 64614 ERPM (14 m/s, within it) 20 ms after 1 m/s
  for (const std::int32_t wild : {kWildErpm, 4614 + 60000}) {
    EXPECT_FALSE(rig.Tick(wild).has_value()) << wild;
    EXPECT_EQ(rig.bridge.last_odometry()->x, before.x) << wild;
  }
  EXPECT_EQ(rig.link->rejected_replies(), 2u);
  EXPECT_EQ(rig.link->Status().state, LinkState::kReady);
  const std::optional<Odometry> after = rig.Tick(4614);
  ASSERT_TRUE(after.has_value());
  EXPECT_DOUBLE_EQ(after->speed, 1.0);
  EXPECT_NEAR(after->x - before.x, 3 * kTick * 1.0, 1e-9);  // 1 m/s over the three ticks
}

TEST(VescLinkTest, FiveImpossibleRepliesInARowAreALostLinkThatBrakes) {
  OdometryRig rig;
  rig.Connect();
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(rig.Tick(4614));
  for (int i = 0; i < 4; ++i) {  // a good reply between them starts the count again
    ASSERT_FALSE(rig.Tick(-kWildErpm));
    ASSERT_FALSE(rig.Tick(kWildErpm));
    ASSERT_TRUE(rig.Tick(4614));
  }
  for (int i = 0; i < 4; ++i) ASSERT_FALSE(rig.Tick(kWildErpm)) << i;
  ASSERT_EQ(rig.link->Status().state, LinkState::kReady);
  try {
    rig.Tick(kWildErpm);
    FAIL() << "the fifth impossible reply in a row did not take the link down";
  } catch (const LinkLostError& e) {
    EXPECT_EQ(e.status().state, LinkState::kLost);
    EXPECT_EQ(std::string(e.what()),
              "memory pipe a: 5 GET_VALUES replies in a row beyond the car's speed or "
              "acceleration (last ERPM 2147483647)");
  }
  EXPECT_EQ(rig.link->rejected_replies(), 13u);
  rig.vesc.Service(rig.now);
  EXPECT_EQ(rig.vesc.command(), (VescMotorCommand{VescControlMode::kCurrentBrake, 20.0}));
}

TEST(VescLinkTest, BoundRepliesForTakesTheCarsErpmLimitAndGain) {
  AckermannCalibration c;
  c.speed_to_erpm_gain = -3000.0;
  c.speed_to_erpm_offset = 1000.0;
  c.erpm_min = -20000.0;
  c.erpm_max = 15000.0;
  VescLinkOptions o;
  BoundRepliesFor(c, o);
  EXPECT_DOUBLE_EQ(o.max_reply_erpm, kReplySpeedFactor * 21000.0);
  EXPECT_DOUBLE_EQ(o.max_reply_erpm_rate, kReplyAcceleration * 3000.0);
  // the defaults are the default (F1TENTH) calibration's
  VescLinkOptions defaults, derived;
  BoundRepliesFor(AckermannCalibration{}, derived);
  EXPECT_DOUBLE_EQ(defaults.max_reply_erpm, derived.max_reply_erpm);
  EXPECT_DOUBLE_EQ(defaults.max_reply_erpm_rate, derived.max_reply_erpm_rate);
}

// A stop signal ends the run through Stop: the car brakes as on a lost link.
TEST(VescLinkTest, StopBrakesAndTakesTheLinkDown) {
  Rig rig;
  rig.Connect();
  rig.Tick({9000.0, 0.5});
  ASSERT_EQ(rig.vesc.command().mode, VescControlMode::kRpm);
  rig.link->Stop("stopped by SIGTERM");
  EXPECT_EQ(rig.link->Status().state, LinkState::kLost);
  EXPECT_EQ(rig.link->Status().reason, "stopped by SIGTERM");
  rig.vesc.Service(rig.now);
  EXPECT_EQ(rig.vesc.command(), (VescMotorCommand{VescControlMode::kCurrentBrake, 20.0}));
  EXPECT_THROW(rig.link->SendTargets({9000.0, 0.5}), LinkLostError);
  EXPECT_THROW(rig.link->PollTelemetry(), LinkLostError);
  rig.link->Stop("again");  // a down link stays as it was
  EXPECT_EQ(rig.link->Status().reason, "stopped by SIGTERM");
}

TEST(VescLinkTest, StopWhileStartingDrivesNothing) {
  MemoryPipe pipe;
  double now = 0.0;
  VescLink link(pipe.a(), [&now] { return now; });
  link.Stop("stopped by SIGINT");
  EXPECT_EQ(link.Status().state, LinkState::kFailedToStart);
  VescDecoder seen;
  const std::vector<Bytes> sent = Drain(pipe.b(), seen);
  ASSERT_EQ(sent.size(), 1u);  // the constructor's FW_VERSION, nothing else
  EXPECT_EQ(EncodeVescFrame(sent[0]), Hex("02 01 00 00 00 03"));
}

TEST(VescLinkTest, RejectsBadOptionsAndTargets) {
  MemoryPipe pipe;
  double now = 0.0;
  const VescLink::Clock clock = [&now] { return now; };
  VescLinkOptions bad;
  bad.telemetry_deadline = 0.0;
  EXPECT_THROW(VescLink(pipe.a(), clock, bad), std::invalid_argument);
  bad = {};
  bad.brake_current = -1.0;
  EXPECT_THROW(VescLink(pipe.a(), clock, bad), std::invalid_argument);
  bad = {};
  bad.max_reply_erpm = 0.0;
  EXPECT_THROW(VescLink(pipe.a(), clock, bad), std::invalid_argument);
  bad = {};
  bad.max_reply_erpm_rate = std::nan("");
  EXPECT_THROW(VescLink(pipe.a(), clock, bad), std::invalid_argument);
  bad = {};
  bad.max_rejected_in_a_row = 0;
  EXPECT_THROW(VescLink(pipe.a(), clock, bad), std::invalid_argument);
  EXPECT_THROW(VescLink(pipe.a(), nullptr), std::invalid_argument);
  VescLink link(pipe.a(), clock);
  EXPECT_THROW(link.SendTargets({std::nan(""), 0.5}), std::invalid_argument);
  EXPECT_THROW(link.SendTargets({1e12, 0.5}), std::invalid_argument);
}

// ---- over a real pseudo-terminal: the link opens the slave as a serial device, exactly as
// it opens /dev/ttyACM0 on the car; the VESC model sits on the master.

// Services the model until it has applied `commands` and answered `replies`.
void PumpVesc(Transport& end, VescFirmwareModel& vesc, double now, std::uint64_t commands,
              std::uint64_t replies) {
  const auto cap = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while ((vesc.counters().commands < commands || vesc.counters().replies < replies) &&
         std::chrono::steady_clock::now() < cap) {
    end.WaitReadable(0.05);
    vesc.Service(now);
  }
}

TEST(VescLinkOverPtyTest, DrivesTheModelAndGoesLostWhenItFallsSilent) {
  PtyTransport vesc_end;
  SerialTransport car_end(vesc_end.slave_path());
  double now = 0.0;
  VescFirmwareModel vesc(vesc_end);
  VescLink link(car_end, [&now] { return now; });
  PumpVesc(vesc_end, vesc, now, 0, 1);
  for (int i = 0; i < 100 && link.Status().state == LinkState::kStarting; ++i) {
    car_end.WaitReadable(0.05);
    link.Service();
  }
  ASSERT_EQ(link.Status().state, LinkState::kReady);
  ASSERT_EQ(link.firmware()->hardware_name, "410");

  std::vector<MotorTelemetry> samples;
  for (int tick = 1; tick <= 25; ++tick) {
    now += kTick;
    VescValues v;
    v.erpm = 1000 * tick;
    vesc.SetValues(v);
    link.SendTargets({1000.0 * tick, 0.5});
    PumpVesc(vesc_end, vesc, now, 2 * tick, link.polls_sent());
    ASSERT_EQ(vesc.command(), (VescMotorCommand{VescControlMode::kRpm, 1000.0 * tick}));
    const std::size_t want = link.polls_sent() - 1;  // every GET_VALUES answered
    for (int i = 0; i < 100 && samples.size() < want; ++i) {
      car_end.WaitReadable(0.05);
      while (std::optional<MotorTelemetry> t = link.PollTelemetry()) samples.push_back(*t);
    }
    ASSERT_EQ(samples.size(), want);
  }
  EXPECT_EQ(samples.back().erpm, 25000.0);
  const double last_reply = samples.back().stamp;

  // silence: the model is no longer serviced
  double lost_at = 0.0;
  while (lost_at == 0.0 && now < last_reply + 2.0) {
    now += kTick;
    try {
      link.SendTargets({25000.0, 0.5});
    } catch (const LinkLostError&) {
      lost_at = now;
    }
  }
  ASSERT_GT(lost_at, 0.0);
  EXPECT_LE(lost_at - last_reply, 1.0);
  // the stop frame reached the far end, last
  VescDecoder seen;
  std::vector<Bytes> written;
  const Bytes stop = EncodeCommandPayload(VescSetCurrentBrake{20.0});
  const auto cap = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while ((written.empty() || written.back() != stop) && std::chrono::steady_clock::now() < cap) {
    vesc_end.WaitReadable(0.05);
    for (Bytes& p : Drain(vesc_end, seen)) written.push_back(std::move(p));
  }
  ASSERT_FALSE(written.empty());
  EXPECT_EQ(written.back(), stop);
}

// One short real-time run: the requirement itself is in wall-clock terms (a stop within 1 s
// of the last reply), so once it is measured with a real clock; the bound is ten deadlines.
TEST(VescLinkOverPtyTest, RealTimeLossIsDetectedWellWithinASecond) {
  PtyTransport vesc_end;
  SerialTransport car_end(vesc_end.slave_path());
  using Steady = std::chrono::steady_clock;
  const Steady::time_point t0 = Steady::now();
  const auto seconds = [t0] { return std::chrono::duration<double>(Steady::now() - t0).count(); };
  VescFirmwareModel vesc(vesc_end);
  VescLink link(car_end, seconds);
  double last_reply = -1.0;
  while (seconds() < 0.3) {  // 0.3 s of normal operation, ticking as fast as it likes
    vesc_end.WaitReadable(0.005);
    vesc.Service(seconds());
    car_end.WaitReadable(0.005);
    if (link.Service().state != LinkState::kReady) continue;
    link.SendTargets({5000.0, 0.5});
    while (std::optional<MotorTelemetry> t = link.PollTelemetry()) last_reply = t->stamp;
  }
  ASSERT_GT(last_reply, 0.0);
  while (link.Service().state == LinkState::kReady && seconds() < last_reply + 3.0) {
    car_end.WaitReadable(0.005);
  }
  const double detected = seconds();
  EXPECT_EQ(link.Status().state, LinkState::kLost);
  EXPECT_LT(detected - last_reply, 1.0);
}

}  // namespace
}  // namespace ddp::bridge
