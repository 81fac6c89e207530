// The record's writer (twin/record/record_writer.h): a new file only, each event one whole
// line as it happens, the hooks chained after those already set, and no record left by a run
// that never ticked.

#include "twin/record/record_writer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "planner/core/input_error.h"
#include "tests/temp_dir_test.h"
#include "tests/twin/twin_cli_runner.h"
#include "twin/record/record_reader.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;
using testing::ReadAll;

class RecordWriterTest : public test::TempDirTest {
 protected:
  RecordWriterTest() : TempDirTest("record_writer") {}
  RecordHeader header_ = [] {
    RecordHeader h;
    h.scenario_file = "x.yaml";
    h.agents = {"ped"};
    return h;
  }();
};

TEST_F(RecordWriterTest, WritesEachEventAsItHappensAfterTheHooksAlreadySet) {
  const fs::path file = dir_ / "r.rec";
  int earlier_inputs = 0;
  {
    RecordWriter writer(file, header_);
    EpisodeOptions episode;
    episode.on_input = [&earlier_inputs](const planner::TickInput&, double) { ++earlier_inputs; };
    writer.Attach(&episode);
    const std::vector<std::uint8_t> poll = {2, 1, 4, 0x40, 0x84, 3};
    episode.on_frame(bridge::TransportTap::Direction::kOut, poll, 0.0);
    planner::TickInput in;
    in.now = 0.02;
    in.observations = {planner::AgentObservation(0.02, 1.0, 2.0, 0.5)};
    episode.on_input(in, in.now);
    // already on disk, whole, before the writer goes
    const Record r = ParseRecord(ReadAll(file), "r.rec");
    EXPECT_EQ(r.frames_out, 1);
    ASSERT_EQ(r.ticks.size(), 1U);
    EXPECT_EQ(r.ticks[0].input.observations[0]->y, 2.0);
    EXPECT_EQ(r.cut_bytes, 0);
    EXPECT_EQ(writer.lines(), 3);
    EXPECT_FALSE(writer.error());
  }
  EXPECT_EQ(earlier_inputs, 1);
  EXPECT_TRUE(fs::exists(file));  // it ticked: kept without its end line
  EXPECT_FALSE(ReadRecord(file).ended);
}

TEST_F(RecordWriterTest, TheEndLineClosesTheRecord) {
  const fs::path file = dir_ / "r.rec";
  {
    RecordWriter writer(file, header_);
    RunMetrics m;
    m.sim_time_s = 1.5;
    m.link_lost = "SIGINT";
    writer.End(m);
  }
  const Record r = ReadRecord(file);  // kept: it ended, even with no tick
  EXPECT_TRUE(r.ended);
  EXPECT_NE(ReadAll(file).find(R"("link_lost":"SIGINT")"), std::string::npos);
}

TEST_F(RecordWriterTest, ARunThatNeverTickedLeavesNoRecord) {
  const fs::path file = dir_ / "r.rec";
  { RecordWriter writer(file, header_); }
  EXPECT_FALSE(fs::exists(file));
}

TEST_F(RecordWriterTest, AnExistingFileIsNeverOverwritten) {
  const fs::path file = dir_ / "r.rec";
  std::ofstream(file) << "an earlier record";
  try {
    RecordWriter writer(file, header_);
    FAIL() << "no error";
  } catch (const planner::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--record " + file.string() +
                                         ": exists (a record is never overwritten: remove it or "
                                         "choose another name)");
  }
  EXPECT_EQ(ReadAll(file), "an earlier record");
  EXPECT_THROW(RecordWriter(dir_ / "no" / "such" / "r.rec", header_), planner::InputError);
}

TEST_F(RecordWriterTest, AScenarioThatIsNotUtf8TextIsRefusedBeforeTheRun) {
  const fs::path file = dir_ / "r.rec";
  header_.scenario_text = "name: \xff\xfe\n";  // a replay could not get the exact text back
  EXPECT_THROW(RecordWriter(file, header_), planner::InputError);
  EXPECT_FALSE(fs::exists(file));
}

}  // namespace
}  // namespace ddp::twin
