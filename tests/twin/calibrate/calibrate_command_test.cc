// `twin calibrate` from the command line (twin/calibrate/calibrate_command): bad options exit
// 2 naming the option before anything is sent, no --yes without a terminal exits 2, and
// against the emulator over a pty the printed or written block holds the configured latency
// and the model's lag.
#include "twin/calibrate/calibrate_command.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tests/temp_dir_test.h"
#include "tests/twin/twin_cli_runner.h"
#include "twin/io/model_paths.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

class CalibrateCommandTest : public test::TempDirTest {
 protected:
  CalibrateCommandTest() : TempDirTest("twin_calibrate") {}
  testing::CliRun Calibrate(const std::string& args) {
    return testing::RunTwin("calibrate " + args, dir_);
  }
};

// The value of `key: V` in a YAML block.
double ValueOf(const std::string& yaml, const std::string& key) {
  const size_t at = yaml.find("  " + key + ": ");
  if (at == std::string::npos) return -1.0;
  return std::strtod(yaml.c_str() + at + key.size() + 4, nullptr);
}

TEST_F(CalibrateCommandTest, BadOptionsExit2NamingTheOption) {
  const std::string ok = "--bridge pty --yes ";
  for (const auto& [args, named] : std::vector<std::pair<std::string, std::string>>{
           {"--yes", "--bridge: required"},
           {"--bridge tcp:1 --yes", "--bridge tcp:1: expected"},
           {ok + "--steps 0.5,3", "--steps 0.5,3: each level"},
           {ok + "--steps 0.5,x", "--steps 0.5,x: each level"},
           {ok + "--steps 0.5", "--steps 0.5: needs two levels"},
           {ok + "--steps 0.5,0.52", "--steps 0.5,0.52: levels in turn"},
           {ok + "--steps 0.5,0.75,0.52 --repeats 2", "levels in turn"},  // 0.52 then 0.5
           {ok + "--max-speed 5", "--max-speed 5: must be a number in [0.1, 2] m/s"},
           {ok + "--repeats 0", "--repeats 0: must be a number in [1, 50]"},
           {ok + "--repeats 2.5", "--repeats 2.5: must be a whole number"},
           {ok + "--hold nan", "--hold nan: must be a number in [1, 10] s"},
           {ok + "--poll-hz 5", "--poll-hz 5: must be a number in [20, 1000] Hz"},
           {ok + "--vesc-latency 0.9", "--vesc-latency 0.9: must be a number in [0, 0.5] s"},
           {ok + "--vesc-firmware 9.99", "--vesc-firmware 9.99: must be a VESC firmware"},
           {"--bridge serial:/dev/null --yes --vesc-latency 0.1", "--vesc-latency: only with"},
           {ok + "--out " + (ModelsDir() / "car.yaml").string(), "--out"},
           {ok + "--out /nonexistent/dir/cal.yaml", "--out"},
           {ok + "--speed 3", "--speed"}}) {
    const testing::CliRun r = Calibrate(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_THAT(r.err, StartsWith("twin: ")) << args;
    EXPECT_THAT(r.err, HasSubstr(named)) << args;
    EXPECT_TRUE(r.out.empty()) << args;
  }
}

// stdin is /dev/null in these runs: no terminal to ask "wheels off the ground?" on.
TEST_F(CalibrateCommandTest, WithoutYesAndWithoutATerminalItExits2BeforeSendingAnything) {
  const testing::CliRun r = Calibrate("--bridge pty");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("--yes: not given, and stdin is not a terminal"));
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("step")));  // nothing was driven
}

// The example, end to end: the block printed, then the same written with --out.
TEST_F(CalibrateCommandTest, AgainstTheEmulatorItPrintsAndWritesTheBlock) {
  const testing::CliRun r = Calibrate("--bridge pty --yes --vesc-latency 0.08");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("\ncalibration:\n"));
  EXPECT_NEAR(ValueOf(r.out, "actuation_latency_s"), 0.08, 0.008) << r.out;
  EXPECT_NEAR(ValueOf(r.out, "speed_loop_time_constant_s"), 0.05, 0.005) << r.out;
  EXPECT_GE(ValueOf(r.out, "speed_loop_overshoot"), 0.0) << r.out;
  EXPECT_GE(ValueOf(r.out, "actuation_latency_spread_s"), 0.0) << r.out;
  EXPECT_THAT(r.err, HasSubstr("latency "));

  const fs::path out = dir_ / "stand.yaml";
  const testing::CliRun w =
      Calibrate("--bridge pty --yes --vesc-latency 0.08 --out " + testing::Quote(out));
  ASSERT_EQ(w.status, 0) << w.err;
  EXPECT_TRUE(w.out.empty());
  EXPECT_EQ(testing::ReadAll(out), r.out);  // lock-step: the same drive, the same block
}

}  // namespace
}  // namespace ddp::twin
