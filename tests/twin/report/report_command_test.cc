// `twin report` end to end (twin/report/report_command.h): on one small scenario with 2 seeds, the
// report's runs are the runs `twin sweep` and `twin run --seed` make (same metrics, wall
// clock aside), its numbers are those computed here from those independent runs, a
// parallel report equals a serial one, and bad options exit 2 with one line naming them.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/spawn_program.h"
#include "tests/twin/crossing_scenario.h"
#include "tests/twin/twin_cli_runner.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::CliRun;
using testing::Quote;
using testing::ReadAll;
using testing::RunTwin;

// the crossing scenario with observation noise, so its two seeds differ; 8 s lets every
// planner reach the goal (5-7 s), 3 s is past the reveal (2 s) for the shorter tests
std::string ScenarioYaml(const std::string& duration) {
  return testing::CrossingScenarioYaml("report_crossing", duration, "walks_on") +
         "observation_noise: {position: 0.02, heading: 0.02}\nseed: 3\n";
}
const std::string kNoRobustness = " --noise none --shift none --speed none --latency none";

// The metrics without the wall-clock fields (the only ones a rerun may change).
json Deterministic(json m) {
  m.erase("wall_time_s");
  m.erase("plan_ms");
  m.erase("report");
  m.erase("id");  // a sweep run's id (the report's is in "report"): compared by the test
  // the sweep's verdicts on the run (expectations_failed, expectations_unchecked, ...)
  for (auto it = m.begin(); it != m.end();) {
    it = it.key().rfind("expectations_", 0) == 0 ? m.erase(it) : std::next(it);
  }
  return m;
}

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

class ReportCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) /
           ("twin_report_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scenario_ = dir_ / "report_crossing.yaml";
    std::ofstream(scenario_) << ScenarioYaml("8.0");
    short_ = dir_ / "report_crossing_short.yaml";
    std::ofstream(short_) << ScenarioYaml("3.0");
  }
  void TearDown() override { fs::remove_all(dir_); }

  CliRun Report(const std::string& args, bool short_run = true) {
    return RunTwin("report " + Quote(short_run ? short_ : scenario_) + " " + args, dir_);
  }

  // exit 2, one line naming the option, nothing written
  void ExpectBad(const std::string& args, const std::string& option) {
    const CliRun r = Report(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(option), std::string::npos) << args << "\n" << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "report.md")) << args;
  }

  fs::path dir_, scenario_, short_;
};

TEST_F(ReportCommandTest, TheReportsRunsAndNumbersAreTheSweepsAndRunsOwn) {
  const fs::path out = dir_ / "out";
  const CliRun r = Report("--seeds 2 --jobs 2 --out " + Quote(out) + kNoRobustness, false);
  ASSERT_EQ(r.status, 0) << r.err;
  const json runs = json::parse(ReadAll(out / "runs.json"));
  ASSERT_EQ(runs.size(), 2u * 3u * 2u);  // truths × planners × seeds

  // seed 0 is the sweep's run, seed 1 the run with --seed 4 (the scenario's seed + 1)
  ASSERT_EQ(
      RunTwin("sweep " + Quote(scenario_) + " --json " + Quote(dir_ / "sweep.json"), dir_).status,
      0);
  const json sweep = json::parse(ReadAll(dir_ / "sweep.json"));
  std::map<std::string, json> independent;  // planner|truth|seed → metrics
  const auto key = [](const json& m) {
    return m["planner"].get<std::string>() + "|" + m["truth"]["ped"].get<std::string>() + "|" +
           std::to_string(m["seed"].get<std::uint64_t>());
  };
  for (const json& m : sweep) independent[key(m)] = m;
  for (const char* planner : {"multi", "most_likely", "conservative"}) {
    for (const char* truth : {"walks_on", "crosses"}) {
      const fs::path f = dir_ / (std::string(planner) + "_" + truth + ".json");
      ASSERT_EQ(RunTwin("run " + Quote(scenario_) + " --planner " + planner +
                            " --truth ped=" + truth + " --seed 4 --json " + Quote(f),
                        dir_)
                    .status,
                0);
      const json m = json::parse(ReadAll(f));
      independent[key(m)] = m;
    }
  }
  ASSERT_EQ(independent.size(), runs.size());
  for (const json& run : runs) {
    const auto it = independent.find(key(run));
    ASSERT_NE(it, independent.end()) << key(run);
    EXPECT_EQ(Deterministic(run), Deterministic(it->second)) << key(run);
    EXPECT_EQ(run["report"]["seed"], run["seed"]);
    // seed 0 is the sweep's run, and so named alike (twin/sweep/run_id.h)
    if (it->second.contains("id")) {
      EXPECT_EQ(run["report"]["id"], it->second["id"]) << key(run);
    }
  }

  // the report's numbers, recomputed from the independent runs
  const std::string md = ReadAll(out / "report.md");
  size_t multi = 0, multi_collided = 0, ml_unlikely = 0, ml_unlikely_collided = 0;
  std::map<std::string, std::vector<double>> multi_goal;  // truth → times
  for (const auto& [k, m] : independent) {
    const bool crosses = m["truth"]["ped"] == "crosses";
    if (m["planner"] == "multi") {
      ++multi;
      multi_collided += m["collided"].get<bool>();
      if (m["reached_goal"].get<bool>()) {
        multi_goal[m["truth"]["ped"]].push_back(m["time_to_goal_s"].get<double>());
      }
    }
    if (m["planner"] == "most_likely" && crosses) {
      // P6 counts the unlikely truths that need a stop: the paired multi run came to rest
      const json& paired =
          independent.at("multi|crosses|" + std::to_string(m["seed"].get<std::uint64_t>()));
      if (paired["min_speed_mps"].get<double>() <= kStoppedSpeedMps) {
        ++ml_unlikely;
        ml_unlikely_collided += m["collided"].get<bool>();
      }
    }
  }
  EXPECT_NE(md.find("| P1 | multi never collides | paper, §II catastrophic assertion; §III-D | " +
                    std::to_string(multi) + " runs | collisions: " +
                    std::to_string(multi_collided) + "/" + std::to_string(multi)),
            std::string::npos)
      << md;
  EXPECT_NE(md.find(" | " + std::to_string(ml_unlikely) + " runs | collided: " +
                    std::to_string(ml_unlikely_collided) + "/" + std::to_string(ml_unlikely)),
            std::string::npos)
      << md;
  for (const auto& [truth, times] : multi_goal) {
    ASSERT_EQ(times.size(), 2u) << truth;
    const std::string row = "| report_crossing | ped=" + truth;
    const size_t at = md.find(row + " ");
    ASSERT_NE(at, std::string::npos) << row;
    const std::string line = md.substr(at, md.find('\n', at) - at);
    EXPECT_NE(line.find(" | 2 | " + Num((times[0] + times[1]) / 2) + " ["), std::string::npos)
        << line;
  }
  // plots: a speed plot per truth, drawn by gnuplot
  for (const char* truth : {"walks_on", "crosses"}) {
    const fs::path png =
        out / "plots" / (std::string("report_crossing__ped-") + truth + "__speed.png");
    ASSERT_TRUE(fs::exists(png)) << png;
    EXPECT_EQ(ReadAll(png).substr(1, 3), "PNG");
    EXPECT_TRUE(fs::exists(png.string().substr(0, png.string().size() - 4) + ".gp"));
  }
}

TEST_F(ReportCommandTest, AParallelReportIsTheSerialOne) {
  const fs::path serial = dir_ / "serial", parallel = dir_ / "parallel";
  // a deviated truth and a latency (the perturbations that change the episode's options),
  // one seed, the short scenario
  const std::string args =
      "--seeds 1 --no-plots --noise none --shift 0.3 --speed none --latency 0.05";
  ASSERT_EQ(Report(args + " --jobs 1 --out " + Quote(serial)).status, 0);
  ASSERT_EQ(Report(args + " --jobs 3 --out " + Quote(parallel)).status, 0);
  const json a = json::parse(ReadAll(serial / "runs.json"));
  const json b = json::parse(ReadAll(parallel / "runs.json"));
  ASSERT_EQ(a.size(), 3u * 2u * 3u);  // (none + 2 perturbations) × truths × planners
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(Deterministic(a[i]), Deterministic(b[i])) << i;
    EXPECT_EQ(a[i]["report"], b[i]["report"]) << i;
  }
  // the markdown differs only in the command line it quotes
  std::string ma = ReadAll(serial / "report.md"), mb = ReadAll(parallel / "report.md");
  ma = ma.substr(ma.find("```\n", 10));
  mb = mb.substr(mb.find("```\n", 10));
  EXPECT_EQ(ma, mb);
  EXPECT_NE(ma.find("| truth 0.3 s later | multi | 2 |"), std::string::npos) << ma;
  EXPECT_FALSE(fs::exists(serial / "plots"));
}

TEST_F(ReportCommandTest, ASeedCountThatIsNotAWholePositiveNumberExits2) {
  const std::string out = " --out " + Quote(dir_ / "out") + kNoRobustness;
  for (const char* bad : {"0", "-1", "nan", "abc", "1.5", "1e3", "1001", "''"}) {
    ExpectBad(std::string("--seeds ") + bad + out, "--seeds");
  }
  ExpectBad("--seeds=-1" + out, "--seeds");
}

TEST_F(ReportCommandTest, AnOutThatCannotTakeTheReportExits2) {
  ExpectBad("--seeds 1 --out " + Quote(dir_ / "missing" / "out"), "--out");
  std::ofstream(dir_ / "file") << "x";
  ExpectBad("--seeds 1 --out " + Quote(dir_ / "file"), "--out");
  ExpectBad("--seeds 1 --out ''", "--out");
  ExpectBad("--seeds 1", "--out");  // required
}

// report.md and runs.json go through twin/io/output_files: a bad target is found before any run
// and leaves nothing, a user's NAME.tmp is never touched, and the two land together.
TEST_F(ReportCommandTest, TheReportFilesAreWrittenAllOrNothing) {
  const fs::path out = dir_ / "out";
  fs::create_directories(out / "runs.json");  // a directory where the file should go
  const CliRun bad = Report("--seeds 1 --no-plots --out " + Quote(out) + kNoRobustness);
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_NE(bad.err.find("runs.json"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.err.find("runs on"), std::string::npos) << bad.err;  // before any run
  EXPECT_FALSE(fs::exists(out / "report.md"));
  fs::remove(out / "runs.json");

  std::ofstream(out / "report.md.tmp") << "mine";
  std::ofstream(out / "runs.json.tmp") << "mine too";
  const CliRun good = Report("--seeds 1 --no-plots --out " + Quote(out) + kNoRobustness);
  ASSERT_EQ(good.status, 0) << good.err;
  EXPECT_EQ(ReadAll(out / "report.md.tmp"), "mine");
  EXPECT_EQ(ReadAll(out / "runs.json.tmp"), "mine too");
  EXPECT_FALSE(json::parse(ReadAll(out / "runs.json")).empty());
  EXPECT_NE(ReadAll(out / "report.md").find("runs.json"), std::string::npos);
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(out)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"report.md", "report.md.tmp", "runs.json",
                                             "runs.json.tmp"}));  // no temporaries left
}

TEST_F(ReportCommandTest, BadOtherOptionsExit2NamingThem) {
  const std::string base = "--seeds 1 --out " + Quote(dir_ / "out") + " ";
  ExpectBad(base + "--jobs 0", "--jobs");
  ExpectBad(base + "--shard 2/2", "--shard");
  ExpectBad(base + "--speed 0", "--speed");
  ExpectBad(base + "--noise=-1", "--noise");
  ExpectBad(base + "--latency x", "--latency");
  ExpectBad(base + "--shift 0.5,,1", "--shift");
  ExpectBad(base + "--margin=-0.1", "--margin");
}

// Issue #18: every accepted level is one the run can use. --noise 1e300 put NaN probabilities
// into the planner, --shift 1e300 exited 1, --margin 1e13 stopped on an internal planner field;
// numbers are plain decimal (0x10 was 16) and --jobs is bounded by the cores.
TEST_F(ReportCommandTest, LevelsMarginAndJobsAreBoundedWhereTheyAreParsed) {
  const std::string base = "--seeds 1 --no-plots --out " + Quote(dir_ / "out") + " ";
  const std::string none = " --noise none --shift none --speed none --latency none";
  ExpectBad(base + "--noise 1e300 --shift none --speed none --latency none", "--noise");
  ExpectBad(base + "--noise 51 --shift none --speed none --latency none", "--noise");
  ExpectBad(base + "--shift 1e300 --noise none --speed none --latency none", "--shift");
  ExpectBad(base + "--shift=-301 --noise none --speed none --latency none", "--shift");
  // within any scenario's 300 s, but beyond this one's 3 s
  ExpectBad(base + "--shift 3.5 --noise none --speed none --latency none",
            "--shift: '3.5': longer than the duration of scenario 'report_crossing' (3 s)");
  ExpectBad(base + "--speed 5.01 --noise none --shift none --latency none", "--speed");
  ExpectBad(base + "--latency 1.01 --noise none --shift none --speed none", "--latency");
  ExpectBad(base + "--margin 1e13" + none, "--margin: '1e13': must be a number in [0, 5] (m)");
  ExpectBad(base + "--margin 0x1" + none, "--margin");
  ExpectBad(base + "--noise 0x10 --shift none --speed none --latency none", "--noise");
  ExpectBad(base + "--noise '1, 2' --shift none --speed none --latency none", "--noise");
  ExpectBad(base + "--noise 1, --shift none --speed none --latency none", "--noise");
  ExpectBad(base + "--seeds 0x1" + none, "--seeds");
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  ExpectBad(base + "--jobs " + std::to_string(4 * cores + 1) + none,
            "--jobs: '" + std::to_string(4 * cores + 1) + "': must be a whole number from 1 to " +
                std::to_string(4 * cores));
  ExpectBad(base + "--jobs 256" + none, "--jobs");
  // the largest of each runs
  const CliRun edge =
      Report(base + "--jobs 1 --noise 50 --shift=-3,3 --speed 5 --latency 1 " + "--margin 5");
  EXPECT_EQ(edge.status, 0) << edge.err;
}

TEST_F(ReportCommandTest, WithoutGnuplotItRefusesUpFrontUnlessToldNoPlots) {
  const fs::path out = dir_ / "out";
  const CliRun r =
      RunTwin("report " + Quote(scenario_) + " --seeds 1 --out " + Quote(out) + kNoRobustness, dir_,
              "PATH=/nonexistent");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("gnuplot"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--no-plots"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "report.md"));
  EXPECT_FALSE(fs::exists(out / "runs.json"));
}

// report created --out before checking its inputs (issue 18): a bad scenario or a name used
// twice leaves no folder
TEST_F(ReportCommandTest, BadInputsLeaveNoOutFolder) {
  const fs::path out = dir_ / "out";
  std::ofstream(dir_ / "bad.yaml") << "name: [unclosed\n";
  const CliRun bad = RunTwin(
      "report " + Quote(short_) + " " + Quote(dir_ / "bad.yaml") + " --seeds 1 --out " + Quote(out),
      dir_);
  EXPECT_EQ(bad.status, 2) << bad.err;
  EXPECT_FALSE(fs::exists(out));
  const CliRun twice =
      RunTwin("report " + Quote(short_) + " " + Quote(scenario_) + " --seeds 1 --out " + Quote(out),
              dir_);  // both are named report_crossing
  EXPECT_EQ(twice.status, 2) << twice.err;
  EXPECT_NE(twice.err.find(short_.string()), std::string::npos) << twice.err;
  EXPECT_NE(twice.err.find(scenario_.string()), std::string::npos) << twice.err;
  EXPECT_FALSE(fs::exists(out));
  const CliRun holds = RunTwin("report " + Quote(short_) + " --seeds 1 --out " + Quote(dir_), dir_);
  EXPECT_EQ(holds.status, 2) << holds.err;
  EXPECT_NE(holds.err.find("--out " + dir_.string() + ": holds the scenario"), std::string::npos)
      << holds.err;
}

// SIGTERM while the report's workers run (issue 18: it left them and the temporaries): the
// workers are stopped and reaped, the temporaries and the --out it made are gone, exit 143
TEST_F(ReportCommandTest, ASigtermStopsTheWorkersAndLeavesNothing) {
  const fs::path out = dir_ / "out";
  const fs::path err = dir_ / "stderr.txt";
  const ddp::test::StoppedRun run = ddp::test::StopWhen(
      {(ddp::test::BinDir() / "twin").string(), "report", scenario_.string(), "--seeds", "20",
       "--jobs", "2", "--out", out.string()},
      {dir_ / "stdout.txt", err, {}, false},
      [&](pid_t pid) {
        return !ddp::test::NamesHolding(out, ".tmp-").empty() &&
               ddp::test::ProcessesInGroup(pid).size() >= 3;  // twin and two workers
      },
      SIGTERM);
  EXPECT_TRUE(run.was_ready) << ReadAll(err);
  EXPECT_TRUE(run.exited) << "ended by the signal, not by twin";
  EXPECT_EQ(run.status, 143) << ReadAll(err);
  EXPECT_TRUE(run.left.empty()) << run.left.size() << " processes left";
  const std::string text = ReadAll(err);
  EXPECT_EQ(text.substr(text.rfind("twin: ")),
            "twin: stopped by SIGTERM (temporaries removed, child processes stopped)\n");
  EXPECT_FALSE(fs::exists(out)) << "the folder it made is still there";
}

}  // namespace
}  // namespace ddp::twin
