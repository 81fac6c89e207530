#include "bridge/vesc/vesc_firmware_model.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <tuple>
#include <vector>

#include "bridge/transport/memory_pipe.h"
#include "bridge/vesc/vesc_commands.h"
#include "bridge/vesc/vesc_errors.h"
#include "bridge/vesc/vesc_frame.h"

namespace ddp::bridge {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Rig {
  MemoryPipe pipe;
  VescFirmwareModel vesc{pipe.b()};

  void Send(const VescCommand& c) { pipe.a().Write(EncodeCommandFrame(c)); }
  std::vector<Bytes> Replies() {
    Bytes raw;
    pipe.a().Read(raw);
    return decoder.Feed(raw, 0.0);
  }
  VescDecoder decoder;
};

TEST(VescFirmwareModelTest, AnswersFwVersionAndGetValues) {
  Rig rig;
  VescValues values;
  values.erpm = -4321;
  values.tachometer = 77;
  values.input_voltage = 11.5;
  rig.vesc.SetValues(values);
  rig.Send(VescFwVersionRequest{});
  rig.Send(VescGetValuesRequest{});
  EXPECT_TRUE(rig.vesc.Service(0.0));
  const std::vector<Bytes> replies = rig.Replies();
  ASSERT_EQ(replies.size(), 2u);
  EXPECT_EQ(DecodeFwVersionReply(replies[0]), VescFwVersion{});
  EXPECT_EQ(DecodeValuesReply(replies[1]), values);
  EXPECT_EQ(rig.vesc.counters().replies, 2u);
  EXPECT_EQ(rig.vesc.command().mode, VescControlMode::kReleased);
}

TEST(VescFirmwareModelTest, HoldsTheLatestMotorCommandAndClampsTheServo) {
  Rig rig;
  const std::pair<VescCommand, VescMotorCommand> cases[] = {
      {VescSetRpm{5000}, {VescControlMode::kRpm, 5000.0}},
      {VescSetDuty{0.25}, {VescControlMode::kDuty, 0.25}},
      {VescSetCurrent{10.0}, {VescControlMode::kCurrent, 10.0}},
      {VescSetCurrentBrake{20.0}, {VescControlMode::kCurrentBrake, 20.0}},
  };
  double now = 0.0;
  for (const auto& [command, held] : cases) {
    rig.Send(command);
    rig.vesc.Service(now += 0.01);
    EXPECT_EQ(rig.vesc.command(), held);
  }
  EXPECT_FALSE(rig.vesc.servo().has_value());
  rig.Send(VescSetServoPos{1.5});
  rig.vesc.Service(now += 0.01);
  EXPECT_EQ(rig.vesc.servo(), 1.0);
  rig.Send(VescSetServoPos{0.3});
  rig.vesc.Service(now += 0.01);
  EXPECT_EQ(rig.vesc.servo(), static_cast<double>(300.0f / 1000.0f));
  EXPECT_EQ(rig.vesc.counters().commands, 6u);
}

TEST(VescFirmwareModelTest, CommandTimeoutCoastsAndTheServoDoesNotFeedIt) {
  Rig rig;
  rig.Send(VescSetRpm{8000});
  rig.Send(VescSetServoPos{0.4});
  rig.vesc.Service(0.0);
  // servo updates keep coming, motor commands do not
  for (double t = 0.1; t <= 1.0; t += 0.1) {
    rig.Send(VescSetServoPos{0.6});
    rig.vesc.Service(t);
  }
  rig.vesc.Service(1.0);
  EXPECT_FALSE(rig.vesc.timed_out());  // after, not at, timeout_msec
  EXPECT_EQ(rig.vesc.command().mode, VescControlMode::kRpm);
  rig.vesc.Service(1.001);
  EXPECT_TRUE(rig.vesc.timed_out());
  EXPECT_EQ(rig.vesc.command(), (VescMotorCommand{VescControlMode::kCurrentBrake, 0.0}));
  EXPECT_EQ(rig.vesc.servo(), static_cast<double>(600.0f / 1000.0f));  // left where it was
  EXPECT_EQ(rig.vesc.counters().timeouts, 1u);
  // ALIVE re-arms the timer but commands nothing
  rig.Send(VescAlive{});
  rig.vesc.Service(2.0);
  EXPECT_FALSE(rig.vesc.timed_out());
  EXPECT_EQ(rig.vesc.command().mode, VescControlMode::kCurrentBrake);
  rig.vesc.Service(2.5);
  EXPECT_FALSE(rig.vesc.timed_out());
  rig.vesc.Service(3.01);
  EXPECT_TRUE(rig.vesc.timed_out());
  EXPECT_EQ(rig.vesc.counters().timeouts, 2u);
}

TEST(VescFirmwareModelTest, ConfiguredTimeoutBrakeAndDisabledTimeout) {
  MemoryPipe pipe;
  VescFirmwareOptions options;
  options.timeout_brake_current = 5.0;
  VescFirmwareModel vesc(pipe.b(), options);
  pipe.a().Write(EncodeCommandFrame(VescSetRpm{1000}));
  vesc.Service(0.0);
  vesc.Service(1.5);
  EXPECT_EQ(vesc.command(), (VescMotorCommand{VescControlMode::kCurrentBrake, 5.0}));

  MemoryPipe pipe2;
  options.command_timeout = 0.0;
  VescFirmwareModel never(pipe2.b(), options);
  pipe2.a().Write(EncodeCommandFrame(VescSetRpm{1000}));
  never.Service(0.0);
  never.Service(100.0);
  EXPECT_FALSE(never.timed_out());
  EXPECT_EQ(never.command().mode, VescControlMode::kRpm);
}

TEST(VescFirmwareModelTest, CountsUnknownAndMalformedPayloads) {
  Rig rig;
  const std::uint8_t set_pos[] = {9, 0, 0, 0, 1};
  const std::uint8_t short_rpm[] = {8, 0, 1};
  rig.pipe.a().Write(EncodeVescFrame(set_pos));
  rig.pipe.a().Write(EncodeVescFrame(short_rpm));
  rig.vesc.Service(0.0);
  EXPECT_EQ(rig.vesc.counters().unknown_ids, 1u);
  EXPECT_EQ(rig.vesc.counters().malformed, 1u);
  EXPECT_EQ(rig.vesc.command().mode, VescControlMode::kReleased);
}

TEST(VescFirmwareModelTest, RejectsAFirmwareWithoutAKnownLayout) {
  MemoryPipe pipe;
  VescFirmwareOptions options;
  options.firmware.major = 7;
  options.firmware.minor = 1;
  EXPECT_THROW(VescFirmwareModel(pipe.b(), options), VescUnsupportedFirmware);
  options = {};
  options.command_timeout = -1.0;
  EXPECT_THROW(VescFirmwareModel(pipe.b(), options), std::invalid_argument);
}

// A model of `release` as shipped, on its own pipe.
struct ReleaseRig {
  explicit ReleaseRig(VescRelease release, double command_timeout = 1.0)
      : vesc(pipe.b(), Options(release, command_timeout)) {}
  static VescFirmwareOptions Options(VescRelease release, double command_timeout) {
    VescFirmwareOptions o = VescFirmwareOptions::ForRelease(release);
    o.command_timeout = command_timeout;
    return o;
  }
  std::vector<Bytes> Ask(const VescCommand& c, double now) {
    pipe.a().Write(EncodeCommandFrame(c));
    vesc.Service(now);
    Bytes raw;
    pipe.a().Read(raw);
    return decoder.Feed(raw, now);
  }
  MemoryPipe pipe;
  VescFirmwareModel vesc;
  VescDecoder decoder;
};

TEST(VescFirmwareModelTest, EachReleaseAnswersInItsOwnLayouts) {
  for (const auto& [release, fw_size, values_size] :
       {std::tuple{VescRelease{5, 2}, 23u, 73u}, std::tuple{VescRelease{5, 3}, 26u, 74u},
        std::tuple{VescRelease{6, 0}, 28u, 74u}, std::tuple{VescRelease{6, 5}, 32u, 74u},
        std::tuple{VescRelease{7, 0}, 32u, 74u}}) {
    ReleaseRig rig(release);
    const std::vector<Bytes> fw = rig.Ask(VescFwVersionRequest{}, 0.0);
    ASSERT_EQ(fw.size(), 1u);
    EXPECT_EQ(fw[0].size(), fw_size) << release.ToString();
    EXPECT_EQ(DecodeFwVersionReply(fw[0]), FwVersionOfRelease(release));
    const std::vector<Bytes> values = rig.Ask(VescGetValuesRequest{}, 0.0);
    ASSERT_EQ(values.size(), 1u);
    EXPECT_EQ(values[0].size(), values_size) << release.ToString();
    EXPECT_EQ(DecodeValuesReply(values[0]).status.has_value(), values_size == 74u);
  }
}

TEST(VescFirmwareModelTest, TheStatusByteReportsTheTimeoutAndTheKillSwitch) {
  ReleaseRig rig({6, 5}, 0.5);
  rig.Ask(VescSetRpm{5000}, 0.0);
  EXPECT_EQ(DecodeValuesReply(rig.Ask(VescGetValuesRequest{}, 0.1).at(0)).status, 0);
  EXPECT_EQ(DecodeValuesReply(rig.Ask(VescGetValuesRequest{}, 0.6).at(0)).status,
            kVescStatusTimeout);
  rig.Ask(VescSetRpm{5000}, 0.7);  // resets it
  EXPECT_EQ(rig.vesc.command(), (VescMotorCommand{VescControlMode::kRpm, 5000.0}));
  rig.vesc.SetKillSwitch(true);
  EXPECT_EQ(rig.vesc.command().mode, VescControlMode::kReleased);
  rig.Ask(VescSetRpm{5000}, 0.8);  // ignored by the motor while the switch is on
  EXPECT_EQ(rig.vesc.command().mode, VescControlMode::kReleased);
  EXPECT_EQ(DecodeValuesReply(rig.Ask(VescGetValuesRequest{}, 0.9).at(0)).status,
            kVescStatusKillSwitch);
  rig.vesc.SetKillSwitch(false);
  rig.Ask(VescSetRpm{4000}, 1.0);
  EXPECT_EQ(rig.vesc.command(), (VescMotorCommand{VescControlMode::kRpm, 4000.0}));
}

TEST(VescFirmwareModelTest, OnlyReleasesBefore503DropAHalfFrame) {
  for (const VescRelease release : {VescRelease{5, 2}, VescRelease{5, 3}}) {
    ReleaseRig rig(release);
    const Bytes frame = EncodeCommandFrame(VescGetValuesRequest{});
    rig.pipe.a().Write(std::vector<std::uint8_t>(frame.begin(), frame.begin() + 3));
    rig.vesc.Service(0.0);
    rig.pipe.a().Write(std::vector<std::uint8_t>(frame.begin() + 3, frame.end()));
    rig.vesc.Service(5.0);  // the rest 5 s later
    const bool waits = release >= VescRelease{5, 3};
    EXPECT_EQ(rig.vesc.decoder_counters().timeouts, waits ? 0u : 1u) << release.ToString();
    EXPECT_EQ(rig.vesc.counters().replies, waits ? 1u : 0u) << release.ToString();
  }
}

TEST(VescFirmwareModelTest, ReportsAFailedTransport) {
  Rig rig;
  rig.pipe.Break("unplugged");
  EXPECT_FALSE(rig.vesc.Service(0.0));
}

}  // namespace
}  // namespace ddp::bridge
