// Replay (twin/record/replay.h): the stack rebuilt from a record's header is the run's, so the
// recorded inputs give the recorded commands bit for bit; an input changed at tick k makes
// tick k the first that differs; another planner is a different stack on the same inputs.

#include "twin/record/replay.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include "tests/temp_dir_test.h"
#include "tests/twin/crossing_scenario.h"
#include "twin/episode/episode.h"
#include "twin/io/model_paths.h"
#include "twin/record/record_reader.h"
#include "twin/record/record_writer.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;

// each test's own folder holds its scenario and record
class ReplayTest : public test::TempDirTest {
 protected:
  ReplayTest() : TempDirTest("replay") {}

  // a recorded run of the crossing (1 s), read back
  Record RecordedRun() {
    const fs::path yaml = dir_ / "crossing.yaml", rec = dir_ / "run.rec";
    std::ofstream(yaml) << testing::CrossingScenarioYaml("replay_crossing", "1.0", "crosses");
    const Scenario sc = LoadScenario(yaml, ModelsDir());
    EpisodeOptions opt;
    {
      RecordWriter writer(rec, RecordHeaderFor(yaml, sc, opt, std::nullopt, "", ModelsDir()));
      writer.Attach(&opt);
      writer.End(RunEpisode(sc, ModelsDir(), opt));
    }
    return ReadRecord(rec);
  }
};

TEST_F(ReplayTest, TheRecordedInputsGiveTheRecordedCommands) {
  const Record record = RecordedRun();
  ASSERT_TRUE(record.ended);
  const ReplayResult r = Replay(record, ModelsDir());
  EXPECT_EQ(r.ticks, static_cast<std::int64_t>(record.ticks.size()));
  EXPECT_EQ(r.differing, 0);
  EXPECT_FALSE(r.first);
}

TEST_F(ReplayTest, AChangedObservationNamesTheFirstTickThatDiffers) {
  Record record = RecordedRun();
  // tick 25 plans (every fifth): the pedestrian is seen a metre further on
  RecordTick& tick = record.ticks.at(25);
  ASSERT_FALSE(tick.input.observations.empty());
  tick.input.observations[0]->y += 1.0;
  const ReplayResult r = Replay(record, ModelsDir());
  ASSERT_TRUE(r.first);
  // no command before the change can differ; the plan it changes acts within the cycle
  EXPECT_GE(r.first->tick, 25);
  EXPECT_LT(r.first->tick, 30);
  const RecordTick& named = record.ticks.at(static_cast<std::size_t>(r.first->tick));
  EXPECT_EQ(r.first->line, named.command_line);
  EXPECT_EQ(r.first->t, named.input.now);
  const double recorded =
      r.first->field == "speed" ? named.command->speed : named.command->steering;
  EXPECT_EQ(r.first->recorded, recorded);
  EXPECT_NE(r.first->replayed, recorded);
  EXPECT_GE(r.differing, 1);
}

TEST_F(ReplayTest, AnotherPlannerIsTheSameStackWithItsOwnPlanner) {
  const Record record = RecordedRun();
  const planner::StackConfig own = RecordedStackConfig(record.header, ModelsDir());
  const planner::StackConfig other =
      RecordedStackConfig(record.header, ModelsDir(), planner::PlannerKind::kConservative);
  EXPECT_EQ(own.planner, planner::PlannerKind::kMulti);
  EXPECT_EQ(other.planner, planner::PlannerKind::kConservative);
  EXPECT_EQ(other.agents.size(), own.agents.size());
  EXPECT_EQ(other.actuation_latency, own.actuation_latency);
  const ReplayResult r = Replay(record, ModelsDir(), planner::PlannerKind::kConservative);
  EXPECT_EQ(r.ticks, static_cast<std::int64_t>(record.ticks.size()));
  EXPECT_GT(r.differing, 0);  // the crossing pedestrian: conservative yields earlier
}

TEST_F(ReplayTest, AHeaderWithAnUnknownPlannerIsBadInput) {
  Record record = RecordedRun();
  record.header.planner = "best";
  EXPECT_THROW(Replay(record, ModelsDir()), planner::InputError);
  record.header.planner = "multi";
  record.header.car_text = "calibration: 3\n";
  EXPECT_THROW(Replay(record, ModelsDir()), planner::InputError);
}

}  // namespace
}  // namespace ddp::twin
