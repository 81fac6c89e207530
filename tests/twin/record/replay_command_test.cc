// `twin run --record` and `twin replay` end to end (twin/record/replay_command.h, README
// "Record and replay"): records of a memory and of a pty run replay with every command the
// same, bit for bit, and hold the same inputs and commands; a changed input makes the replay
// name the first tick that differs (exit 1); a cut record — by hand or by SIGKILL of a
// realtime run — replays up to its end; a corrupt middle line is exit 2 naming its number;
// another planner's differences are summarised (exit 0); a record is never overwritten.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/skip_or_fail.h"
#include "tests/spawn_program.h"
#include "tests/temp_dir_test.h"
#include "tests/test_paths.h"
#include "tests/twin/crossing_scenario.h"
#include "tests/twin/twin_cli_runner.h"
#include "twin/record/record_reader.h"
#include "twin/render/gl_context.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;
using testing::CliRun;
using testing::Quote;
using testing::ReadAll;
using nlohmann::json;

std::uint64_t Bits(double v) { return std::bit_cast<std::uint64_t>(v); }

std::vector<std::string> Lines(const fs::path& file) {
  std::vector<std::string> lines;
  std::istringstream in(ReadAll(file));
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

void WriteLines(const fs::path& file, const std::vector<std::string>& lines) {
  std::ofstream out(file, std::ios::binary);
  for (const std::string& l : lines) out << l << "\n";
}

class ReplayCommandTest : public test::TempDirTest {
 protected:
  ReplayCommandTest() : TempDirTest("twin_replay") {}
  void SetUp() override {
    TempDirTest::SetUp();
    scenario_ = dir_ / "crossing.yaml";
    std::ofstream(scenario_) << testing::CrossingScenarioYaml("replay_crossing", "1.0", "crosses");
  }
  CliRun Twin(const std::string& args) { return testing::RunTwin(args, dir_); }
  // records a run of the scenario with `options` into `name`; its path
  fs::path RecordRun(const std::string& name, const std::string& options = "") {
    fs::path rec = dir_ / name;
    const CliRun r = Twin("run " + Quote(scenario_) + " --record " + Quote(rec) + " " + options);
    EXPECT_EQ(r.status, 0) << r.err;
    return rec;
  }
  fs::path scenario_;
};

TEST_F(ReplayCommandTest, MemoryAndPtyRecordsReplayIdentically) {
  const fs::path memory = RecordRun("memory.rec");
  const fs::path pty = RecordRun("pty.rec", "--bridge pty");
  for (const fs::path& rec : {memory, pty}) {
    const CliRun r = Twin("replay " + Quote(rec));
    EXPECT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("the same as recorded, bit for bit"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the run's end line"), std::string::npos) << r.out;
  }
  // and the two runs were one: the same inputs and commands at every tick
  const Record a = ReadRecord(memory), b = ReadRecord(pty);
  EXPECT_EQ(a.header.bridge, "memory");
  EXPECT_EQ(b.header.bridge, "pty");
  ASSERT_EQ(a.ticks.size(), b.ticks.size());
  ASSERT_GE(a.ticks.size(), 50U);  // 1 s at 50 Hz
  for (std::size_t i = 0; i < a.ticks.size(); ++i) {
    ASSERT_TRUE(a.ticks[i].command && b.ticks[i].command) << i;
    EXPECT_EQ(Bits(a.ticks[i].command->speed), Bits(b.ticks[i].command->speed)) << i;
    EXPECT_EQ(Bits(a.ticks[i].command->steering), Bits(b.ticks[i].command->steering)) << i;
    ASSERT_EQ(a.ticks[i].input.odometry.has_value(), b.ticks[i].input.odometry.has_value()) << i;
    if (a.ticks[i].input.odometry) {
      EXPECT_EQ(Bits(a.ticks[i].input.odometry->speed), Bits(b.ticks[i].input.odometry->speed));
    }
  }
  EXPECT_GT(a.frames_out, static_cast<std::int64_t>(a.ticks.size()));  // polls and commands
  EXPECT_GT(a.frames_in, 0);
  EXPECT_GT(a.plans, 0);
  EXPECT_EQ(a.truth.size(), a.ticks.size() + 1);  // t = 0 and after every tick
}

TEST_F(ReplayCommandTest, AChangedInputNamesTheFirstTickThatDiffers) {
  const fs::path rec = RecordRun("run.rec");
  std::vector<std::string> lines = Lines(rec);
  // tick 20 (a planning tick): the odometry says the car is 0.5 m/s faster than it was
  std::size_t changed = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    json j = json::parse(lines[i]);
    if (j["e"] == "input" && j["tick"] == 20) {
      j["odometry"]["speed"] = j["odometry"]["speed"].get<double>() + 0.5;
      lines[i] = j.dump();
      changed = i;
    }
  }
  ASSERT_GT(changed, 0U);
  WriteLines(rec, lines);
  const CliRun r = Twin("replay " + Quote(rec));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("replay differs from the record at tick 20 (t = 0.400 s, line " +
                       std::to_string(changed + 2) + "): "),
            std::string::npos)
      << r.err;  // the command is the line after the input
  EXPECT_NE(r.err.find("recorded "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(", replayed "), std::string::npos) << r.err;
}

TEST_F(ReplayCommandTest, ACutRecordReplaysUpToItsEnd) {
  const fs::path rec = RecordRun("run.rec");
  const std::string text = ReadAll(rec);
  std::ofstream(rec, std::ios::binary | std::ios::trunc) << text.substr(0, text.size() / 2);
  const Record cut = ReadRecord(rec);
  ASSERT_GT(cut.cut_bytes, 0);
  std::int64_t commands = 0;
  for (const RecordTick& t : cut.ticks) commands += t.command.has_value();
  const CliRun r = Twin("replay " + Quote(rec));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("no end line (the run did not finish); a cut last line ("),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("replayed      " + std::to_string(commands) + " ticks"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("the same as recorded"), std::string::npos) << r.out;
}

TEST_F(ReplayCommandTest, ARecordOfAKilledRunReplaysUpToItsEnd) {
  const fs::path rec = dir_ / "killed.rec";
  // a realtime run (1 s of wall time) killed outright once it has recorded some ticks
  const test::StoppedRun run = test::StopWhen(
      {(test::BinDir() / "twin").string(), "run", scenario_.string(), "--realtime", "--record",
       rec.string()},
      {dir_ / "stdout.txt", dir_ / "stderr.txt", {}, false},
      [&rec](pid_t) {
        const std::string text = ReadAll(rec);
        return std::count(text.begin(), text.end(), '\n') > 60;
      },
      SIGKILL);
  ASSERT_TRUE(run.was_ready) << ReadAll(dir_ / "stderr.txt");
  EXPECT_EQ(run.status, 128 + SIGKILL);
  const CliRun r = Twin("replay " + Quote(rec));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("no end line (the run did not finish)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the same as recorded"), std::string::npos) << r.out;
}

TEST_F(ReplayCommandTest, ACorruptMiddleLineIsExit2NamingItsNumber) {
  const fs::path rec = RecordRun("run.rec");
  std::vector<std::string> lines = Lines(rec);
  ASSERT_GT(lines.size(), 40U);
  lines[29] = lines[29].substr(0, lines[29].size() / 2);  // line 30, cut in the middle
  WriteLines(rec, lines);
  const CliRun r = Twin("replay " + Quote(rec));
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "twin: " + rec.string() + ": line 30: not a JSON line\n");
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST_F(ReplayCommandTest, AnotherPlannerSummarisesWhereItsCommandsDiffer) {
  const fs::path rec = RecordRun("run.rec");
  const CliRun r = Twin("replay " + Quote(rec) + " --planner conservative");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("planner       conservative instead of multi: "), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(" commands differ; the first at tick "), std::string::npos) << r.out;
  // its own planner named again is no swap
  const CliRun same = Twin("replay " + Quote(rec) + " --planner multi");
  EXPECT_EQ(same.status, 0) << same.err;
  EXPECT_NE(same.out.find("bit for bit"), std::string::npos) << same.out;
}

TEST_F(ReplayCommandTest, ARecordIsNeverOverwrittenAndBadInputIsExit2) {
  const fs::path rec = dir_ / "old.rec";
  std::ofstream(rec) << "an earlier record\n";
  CliRun r = Twin("run " + Quote(scenario_) + " --record " + Quote(rec));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--record " + rec.string() + ": exists"), std::string::npos) << r.err;
  EXPECT_EQ(ReadAll(rec), "an earlier record\n");
  r = Twin("replay " + Quote(rec));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(rec.string() + ": line 1: not a JSON line"), std::string::npos) << r.err;
  r = Twin("replay " + Quote(dir_ / "missing.rec"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.rec: cannot be read"), std::string::npos) << r.err;
  r = Twin("replay " + Quote(rec) + " --planner best");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--planner best"), std::string::npos) << r.err;
  // a run whose link never comes up leaves no record (nothing to replay)
  r = Twin("run " + Quote(scenario_) + " --record " + Quote(dir_ / "none.rec") +
           " --bridge serial:/nonexistent/tty");
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(dir_ / "none.rec"));
}

TEST_F(ReplayCommandTest, AReplayDrawsTheRecordedRun) {
  try {
    render::ProbeGl(render::GlBackend::kOsmesa);
  } catch (const render::GlUnavailable& e) {
    DDPLAN_SKIP_OR_FAIL() << "no OSMesa here: " << e.what();
  }
  const fs::path rec = RecordRun("run.rec");
  const fs::path sheet = dir_ / "sheet.png";
  const CliRun r =
      Twin("replay " + Quote(rec) + " --sheet " + Quote(sheet) + " --gl osmesa --size 160x120");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("clip          "), std::string::npos) << r.out;
  EXPECT_GT(fs::file_size(sheet), 1000U);
}

}  // namespace
}  // namespace ddp::twin
