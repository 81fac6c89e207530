#include "bridge/vesc/vesc_firmware_model.h"

#include <gtest/gtest.h>

#include <stdexcept>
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
  EXPECT_EQ(DecodeValuesReply(replies[1], VescValuesLayout::kFw3_60), values);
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
  options.firmware.major = 6;
  options.firmware.minor = 0;
  EXPECT_THROW(VescFirmwareModel(pipe.b(), options), VescUnsupportedFirmware);
  options = {};
  options.command_timeout = -1.0;
  EXPECT_THROW(VescFirmwareModel(pipe.b(), options), std::invalid_argument);
}

TEST(VescFirmwareModelTest, ReportsAFailedTransport) {
  Rig rig;
  rig.pipe.Break("unplugged");
  EXPECT_FALSE(rig.vesc.Service(0.0));
}

}  // namespace
}  // namespace ddp::bridge
