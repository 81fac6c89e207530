#include "twin/car/car_link.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "bridge/core/drive_command.h"
#include "bridge/vesc/vesc_firmware_model.h"
#include "bridge/vesc/vesc_fw_version.h"
#include "tests/twin/crossing_scenario.h"
#include "tests/twin/mujoco_test_fixture.h"
#include "tests/twin/silent_vesc.h"
#include "twin/episode/episode.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {
namespace {

TEST(BridgeSpec, ParsesTheThreeKinds) {
  EXPECT_EQ(BridgeSpec::Parse("memory").kind, BridgeSpec::Kind::kMemory);
  EXPECT_EQ(BridgeSpec::Parse("pty").kind, BridgeSpec::Kind::kPty);
  const BridgeSpec s = BridgeSpec::Parse("serial:/dev/ttyACM0");
  EXPECT_EQ(s.kind, BridgeSpec::Kind::kSerial);
  EXPECT_EQ(s.device, "/dev/ttyACM0");
  EXPECT_TRUE(s.real_car());
  EXPECT_EQ(s.ToString(), "serial:/dev/ttyACM0");
  for (const char* bad : {"", "serial:", "tcp:1", "Memory"}) {
    EXPECT_THROW(BridgeSpec::Parse(bad), std::invalid_argument) << bad;
  }
}

class CarLinkTest : public testing::MujocoTest {
 protected:
  // A tick's decision: 1 m/s straight ahead.
  static std::optional<bridge::DriveCommand> Drive(const std::optional<bridge::Odometry>&) {
    return bridge::DriveCommand{1.0, 0.0};
  }
  // `ticks` ticks of driving, the physics stepping between them.
  static void DriveFor(CarLink& link, World& world, int ticks) {
    for (int tick = 0; tick < ticks; ++tick) {
      ASSERT_TRUE(link.Tick(Drive));
      world.Step(10);
    }
  }

  // A memory link to the emulator in `world`, ten ticks into driving at 1 m/s.
  std::unique_ptr<CarLink> DrivingLink(World& world) {
    world.Reset({0.0, -0.3, 0.0}, 1.0);
    auto link = std::make_unique<CarLink>(BridgeSpec::Parse("memory"), car_, world,
                                          [&world] { return world.time(); });
    link->Connect();
    DriveFor(*link, world, 10);
    return link;
  }

  CarConfig car_ = LoadCarConfig(Models() / "car.yaml");
};

TEST_F(CarLinkTest, MemoryAndPtyHandshakeAndCarryTelemetry) {
  for (const char* kind : {"memory", "pty"}) {
    World world(Models(), Scene("street"), {});
    world.Reset({0.0, -0.3, 0.0}, 1.0);
    CarLink link(BridgeSpec::Parse(kind), car_, world, [&world] { return world.time(); });
    link.Connect();
    ASSERT_EQ(link.link().Status().state, bridge::LinkState::kReady) << kind;
    ASSERT_TRUE(link.link().firmware()) << kind;
    int with_odometry = 0;
    std::optional<bridge::Odometry> last;
    for (int tick = 0; tick < 25; ++tick) {
      const auto sent = link.Tick([&](const std::optional<bridge::Odometry>& odometry) {
        if (odometry) ++with_odometry;
        last = odometry;
        return std::optional<bridge::DriveCommand>({1.0, 0.0});
      });
      ASSERT_TRUE(sent) << kind;
      // the emulator is the world's controller: it acts on the command as the physics steps
      world.Step(10);
    }
    EXPECT_GE(with_odometry, 23) << kind;  // one GET_VALUES reply per 50 Hz tick
    EXPECT_NEAR(world.Ego().wheel_speed, 1.0, 0.1) << kind;
    ASSERT_TRUE(last) << kind;
    EXPECT_NEAR(last->speed, 1.0, 0.1) << kind;  // the emulator's ERPM, through the codec
    // a tick that decides to send nothing sends nothing (the run is over)
    EXPECT_FALSE(link.Tick([](const std::optional<bridge::Odometry>&) {
      return std::optional<bridge::DriveCommand>();
    })) << kind;
  }
}

TEST_F(CarLinkTest, ADeviceThatCannotBeOpenedIsASetupError) {
  World world(Models(), Scene("street"), {});
  EXPECT_THROW(
      CarLink(BridgeSpec::Parse("serial:/dev/ddplan_no_such_tty"), car_, world, [] { return 0.0; }),
      BridgeSetupError);
}

// The emulated VESC as any supported release, behind the in-memory pipe and a real pty: the
// link starts on its FW_VERSION and reads its GET_VALUES layout.
TEST_F(CarLinkTest, TheEmulatorSpeaksEachSupportedRelease) {
  for (const bridge::VescRelease release :
       {bridge::VescRelease{3, 60}, bridge::VescRelease{5, 2}, bridge::VescRelease{5, 3},
        bridge::VescRelease{6, 0}, bridge::VescRelease{6, 5}, bridge::VescRelease{7, 0}}) {
    for (const char* kind : {"memory", "pty"}) {
      SCOPED_TRACE(release.ToString() + " " + kind);
      World world(Models(), Scene("street"), {});
      world.Reset({0.0, -0.3, 0.0}, 1.0);
      VescEmulatorOptions eo;
      eo.release = release;
      CarLink link(
          BridgeSpec::Parse(kind), car_, world, [&world] { return world.time(); }, eo);
      link.Connect();
      ASSERT_EQ(link.link().Status().state, bridge::LinkState::kReady);
      EXPECT_EQ(link.link().firmware()->release(), release);
      int with_odometry = 0;
      for (int tick = 0; tick < 10; ++tick) {
        ASSERT_TRUE(link.Tick([&](const std::optional<bridge::Odometry>& odometry) {
          with_odometry += odometry.has_value();
          return std::optional<bridge::DriveCommand>({1.0, 0.0});
        }));
        world.Step(10);
      }
      EXPECT_GE(with_odometry, 9);
      EXPECT_EQ(link.link().ignored_replies(), 0u);
    }
  }
}

// A FW 5.03+ controller's kill switch (its status byte) ends the ticks as a lost link does,
// saying so.
TEST_F(CarLinkTest, TheControllersKillSwitchEndsTheTicks) {
  World world(Models(), Scene("street"), {});
  const std::unique_ptr<CarLink> driving = DrivingLink(world);
  CarLink& link = *driving;
  link.emulator()->SetKillSwitch(true);
  try {
    link.Tick(Drive);
    FAIL() << "the kill switch did not end the ticks";
  } catch (const bridge::LinkLostError& e) {
    EXPECT_EQ(e.status().controller_stop, bridge::ControllerStop::kKillSwitch);
    EXPECT_NE(std::string(e.what()).find("kill switch active"), std::string::npos) << e.what();
  }
}

// A controller whose command timeout fires between the 50 Hz commands (5 ms): a 5.03+
// release reports it in its status byte and the run ends, controller_stop saying why; 5.02
// has no status byte, so its run goes on (the motor released between commands).
TEST_F(CarLinkTest, TheControllersCommandTimeoutEndsTheRunFrom503On) {
  const Scenario sc = ParseScenario(testing::CrossingScenarioYaml("timeout", "2.0", "walks_on"),
                                    "timeout.yaml", Models());
  EpisodeOptions opt;
  opt.vesc.command_timeout = 0.005;
  const RunMetrics m = RunEpisode(sc, Models(), opt);
  ASSERT_TRUE(m.link_lost.has_value());
  EXPECT_EQ(m.controller_stop, std::optional<std::string>("command timeout"));
  EXPECT_NE(m.link_lost->find("command timeout fired"), std::string::npos) << *m.link_lost;
  EXPECT_LT(m.sim_time_s, 0.5);  // within the telemetry deadline of driving, plus a tick
  EXPECT_EQ(ToJson(m).at("controller_stop"), "command timeout");
  opt.vesc.release = bridge::VescRelease{5, 2};
  const RunMetrics old = RunEpisode(sc, Models(), opt);
  EXPECT_FALSE(old.link_lost.has_value()) << *old.link_lost;
  EXPECT_FALSE(old.controller_stop.has_value());
  EXPECT_FALSE(ToJson(old).contains("controller_stop"));  // written only when set
}

// A stop signal's path: Stop brakes the car (the emulator applies SET_CURRENT_BRAKE) and the
// next tick reports the link down.
TEST_F(CarLinkTest, StopBrakesTheCarAndEndsTheTicks) {
  World world(Models(), Scene("street"), {});
  const std::unique_ptr<CarLink> driving = DrivingLink(world);
  CarLink& link = *driving;
  ASSERT_EQ(link.emulator()->firmware().command().mode, bridge::VescControlMode::kRpm);
  link.Stop("stopped by SIGINT");
  world.Step(1);  // the emulator reads the frames as the physics steps
  EXPECT_EQ(link.emulator()->firmware().command(),
            (bridge::VescMotorCommand{bridge::VescControlMode::kCurrentBrake, 20.0}));
  try {
    link.Tick(Drive);
    FAIL() << "a stopped link ticked";
  } catch (const bridge::LinkLostError& e) {
    EXPECT_EQ(std::string(e.what()), "stopped by SIGINT");
  }
}

// A real car whose VESC answers for half a second and then goes silent, on the far end of a
// pty: the run ends with link_lost within a second of the last reply, and the car was told
// to brake after the silence began.
TEST_F(CarLinkTest, ALostLinkBrakesAndEndsTheRunWithinASecond) {
  testing::SilentVesc vesc(0.5, 4614);  // rolling at 1 m/s
  Scenario sc = ParseScenario(testing::CrossingScenarioYaml("lost", "4.0", "walks_on"), "lost.yaml",
                              Models());
  EpisodeOptions opt;
  opt.realtime = true;
  opt.bridge = BridgeSpec::Parse(vesc.bridge());
  const RunMetrics m = RunEpisode(sc, Models(), opt);
  const double ended = vesc.Seconds();
  vesc.Stop();
  ASSERT_TRUE(m.link_lost.has_value());
  EXPECT_EQ(m.bridge, vesc.bridge());
  ASSERT_GT(vesc.silent_at(), 0.0);
  EXPECT_LT(ended - vesc.silent_at(), 1.0) << *m.link_lost;
  EXPECT_GE(vesc.brake_at(), vesc.silent_at()) << "no SET_CURRENT_BRAKE after the silence";
  EXPECT_LT(vesc.brake_at() - vesc.silent_at(), 1.0);
  EXPECT_GT(m.progress_m, 0.1);  // the car's own (odometry) progress while the link held
}

// The same stack over a real pseudo-terminal (the car's serial code path) as over the
// in-memory pipe: the same outcome for every shipped scenario under multi.
TEST_F(CarLinkTest, EveryShippedScenarioOverAPtyHasTheOutcomeOfMemory) {
  for (const auto& entry : std::filesystem::directory_iterator(Models() / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario sc = LoadScenario(entry.path(), Models());
    EpisodeOptions opt;
    const RunMetrics mem = RunEpisode(sc, Models(), opt);
    opt.bridge = BridgeSpec::Parse("pty");
    const RunMetrics pty = RunEpisode(sc, Models(), opt);
    const std::string what = entry.path().filename().string();
    EXPECT_EQ(pty.bridge, "pty");
    EXPECT_EQ(pty.collided, mem.collided) << what;
    EXPECT_EQ(pty.reached_goal, mem.reached_goal) << what;
    EXPECT_NEAR(pty.min_clearance_m, mem.min_clearance_m, 0.005) << what;
    EXPECT_FALSE(pty.link_lost) << what << ": " << pty.link_lost.value_or("");
  }
}

}  // namespace
}  // namespace ddp::twin
