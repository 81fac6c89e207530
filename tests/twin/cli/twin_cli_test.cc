// The `twin` command line (twin/cli/twin_main.cc): bad input of every class ends with exit status
// 2, one line on stderr naming the file and the field, and no output file; a good run prints
// the one-screen summary and writes the metrics (FORMATS.md §4) and the per-cycle plans
// (FORMATS.md §2).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "bridge/transport/pty_transport.h"
#include "bridge/vesc/vesc_firmware_model.h"
#include "bridge/vesc/vesc_fw_version.h"
#include "tests/test_paths.h"
#include "tests/twin/crossing_scenario.h"
#include "tests/twin/twin_cli_runner.h"
#include "twin/sense/input_counters.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// tests/twin/crossing_scenario.h, its pedestrian walking on; 1 s keeps the good run short.
const std::string kScenario = testing::CrossingScenarioYaml(
    "cli_crossing", "1.0", "walks_on", "a pedestrian may cross in front of the car");

using testing::CliRun;
using testing::Quote;
using testing::ReadAll;

class TwinCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    std::replace(name.begin(), name.end(), '/', '_');
    // the pid keeps concurrent runs of the suite (two build trees) apart
    dir_ = fs::path(::testing::TempDir()) / ("twin_cli_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes a scenario file: kScenario with `from` replaced by `to` (which must occur).
  fs::path Scenario(const std::string& file, const std::string& from = "",
                    const std::string& to = "") {
    std::string text = kScenario;
    if (!from.empty()) {
      const size_t at = text.find(from);
      EXPECT_NE(at, std::string::npos) << "the edit '" << from << "' does not apply";
      if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    fs::path p = dir_ / file;
    std::ofstream(p) << text;
    return p;
  }

  // Runs build/bin/twin with args, capturing stdout and stderr.
  CliRun Twin(const std::string& args) { return testing::RunTwin(args, dir_); }

  fs::path dir_;
};

// One class of bad input: the scenario edit, the command line, what the message must name.
struct BadInputCase {
  std::string name;
  std::string from, to;               ///< edit of kScenario ("" for none)
  std::string args;                   ///< after `twin`; {S} is the scenario, {J} the json
  std::vector<std::string> mentions;  ///< substrings of the one stderr line; {S} as above
};

class TwinCliBadInputTest : public TwinCliTest,
                            public ::testing::WithParamInterface<BadInputCase> {};

std::string Expand(std::string s, const fs::path& scenario, const fs::path& json_file) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"{S}", scenario.string()},
                                   {"{J}", json_file.string()}}) {
    for (size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
  }
  return s;
}

TEST_P(TwinCliBadInputTest, ExitsWithStatus2AndOneLineAndWritesNothing) {
  const BadInputCase& c = GetParam();
  const fs::path scenario = Scenario("bad.yaml", c.from, c.to);
  const fs::path json_file = dir_ / "metrics.json";
  const CliRun r = Twin(Expand(c.args, Quote(scenario), Quote(json_file)));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(r.out.empty() || r.out.find("scenario ") == std::string::npos)
      << "no summary for bad input: " << r.out;
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.back(), '\n');
  for (const std::string& m : c.mentions) {
    EXPECT_NE(r.err.find(Expand(m, scenario, json_file)), std::string::npos)
        << "stderr should name '" << Expand(m, scenario, json_file) << "': " << r.err;
  }
  EXPECT_FALSE(fs::exists(json_file)) << "a bad run wrote " << json_file;
  EXPECT_FALSE(fs::exists(json_file.string() + ".tmp"));
}

constexpr char kRun[] = "run {S} --json {J}";

// A bad command line on the unedited scenario.
BadInputCase OptionCase(std::string name, std::string args, std::vector<std::string> mentions) {
  return BadInputCase{std::move(name), "", "", std::move(args), std::move(mentions)};
}

INSTANTIATE_TEST_SUITE_P(
    Classes, TwinCliBadInputTest,
    ::testing::Values(
        BadInputCase{"YamlDoesNotParse",
                     "name: cli_crossing",
                     "name: [cli_crossing",
                     kRun,
                     {"{S}: ", "line ", "does not parse"}},
        BadInputCase{"MissingGoal", "  goal: 7.1\n", "", kRun, {"{S}: ", "ego.goal", "missing"}},
        BadInputCase{"MistypedDuration",
                     "duration: 1.0",
                     "duration: long",
                     kRun,
                     {"{S}: ", "duration", "number"}},
        BadInputCase{
            "MistypedEgoSpeed", "  speed: 1.5", "  speed: fast", kRun, {"{S}: ", "ego.speed"}},
        BadInputCase{"EgoPathOfOnePoint",
                     "[[0.9, -0.3], [14.0, -0.3]]",
                     "[[0.9, -0.3]]",
                     kRun,
                     {"{S}: ", "ego.path", "two points"}},
        BadInputCase{"FuturePathOfOnePoint",
                     "[[3.0, 0.75], [5.0, 0.75], [5.0, -2.0]]",
                     "[[3.0, 0.75]]",
                     kRun,
                     {"{S}: ", "agents[0].futures[1].path", "two points"}},
        BadInputCase{"ProbabilitiesDoNotSumTo1",
                     "probability: 0.2",
                     "probability: 0.3",
                     kRun,
                     {"{S}: ", "agents[0].futures", "sum"}},
        BadInputCase{"TruthNamesNoFutureInTheFile",
                     "truth: walks_on",
                     "truth: flies",
                     kRun,
                     {"{S}: ", "agents[0].truth", "flies"}},
        BadInputCase{"TruthNamesNoFutureOnTheCommandLine",
                     "",
                     "",
                     "run {S} --json {J} --truth ped=flies",
                     {"{S}: ", "--truth ped=flies", "flies"}},
        BadInputCase{"TruthNamesNoAgent",
                     "",
                     "",
                     "run {S} --json {J} --truth nobody=x",
                     {"{S}: ", "--truth nobody=x", "nobody"}},
        BadInputCase{
            "TruthWithoutFuture", "", "", "run {S} --json {J} --truth ped", {"--truth ped"}},
        BadInputCase{
            "SceneDoesNotExist", "scene: street", "scene: moon", kRun, {"{S}: ", "scene", "moon"}},
        BadInputCase{"MisspeltKey",
                     "duration: 1.0",
                     "durration: 1.0",
                     kRun,
                     {"{S}: ", "durration", "did you mean 'duration'"}},
        BadInputCase{
            "ShardOutOfRange", "", "", "sweep {S} --json {J} --shard 3/2", {"--shard 3/2"}},
        BadInputCase{
            "UnknownPlanner", "", "", "run {S} --json {J} --planner bold", {"--planner", "bold"}},
        BadInputCase{
            "UnknownSolver", "", "", "run {S} --json {J} --solver nosuch", {"--solver", "nosuch"}},
        BadInputCase{
            "UnknownBridge", "", "", "run {S} --json {J} --bridge tcp:1", {"--bridge tcp:1"}},
        BadInputCase{"BridgeDeviceCannotBeOpened",
                     "",
                     "",
                     "run {S} --json {J} --bridge serial:/dev/ddplan_no_such_tty",
                     {"--bridge serial:/dev/ddplan_no_such_tty", "No such file"}},
        BadInputCase{"NegativeVescLatency",
                     "",
                     "",
                     "run {S} --json {J} --vesc-latency -1",
                     {"--vesc-latency"}},
        BadInputCase{"LocalisationRateZero",
                     "duration: 1.0",
                     "duration: 1.0\nlocalisation: {rate_hz: 0}",
                     kRun,
                     {"{S}: ", "localisation.rate_hz"}},
        // issue #12: limits, strict YAML and options, each exit 2 naming field and limit
        BadInputCase{"DurationThatOverflowedTheTickCount",
                     "duration: 1.0",
                     "duration: 42949673",
                     kRun,
                     {"{S}: ", "duration: must be at most 300 s (scenario limit)"}},
        BadInputCase{"DurationOf1e9",
                     "duration: 1.0",
                     "duration: 1e9",
                     kRun,
                     {"{S}: ", "duration", "scenario limit"}},
        BadInputCase{"DurationOfHoursAndAGoalNeverReached",
                     "duration: 1.0\nego:\n  path: [[0.9, -0.3], [14.0, -0.3]]\n  speed: 1.5\n"
                     "  goal: 7.1",
                     "duration: 42949672\nego:\n  path: [[0.9, -0.3], [14.0, -0.3]]\n"
                     "  speed: 1.5\n  goal: 1e6",
                     kRun,
                     {"{S}: ", "duration", "scenario limit"}},
        BadInputCase{"GoalBeyondThePath",
                     "goal: 7.1",
                     "goal: 1e6",
                     kRun,
                     {"{S}: ", "ego.goal", "beyond the end of ego.path"}},
        BadInputCase{"AgentOf1e8Metres",
                     "size: [0.3, 0.3]",
                     "size: [0.3, 1e8]",
                     kRun,
                     {"{S}: ", "agents[0].size[1]", "scenario limit"}},
        BadInputCase{"EgoSpeedOf1e6",
                     "  speed: 1.5",
                     "  speed: 1e6",
                     kRun,
                     {"{S}: ", "ego.speed", "scenario limit"}},
        BadInputCase{"PathPointAt1e12",
                     "[[0.9, -0.3], [14.0, -0.3]]",
                     "[[0.9, -0.3], [1e12, -0.3]]",
                     kRun,
                     {"{S}: ", "ego.path[1][0]", "scenario limit"}},
        BadInputCase{"NoJerkWeightAsPlanRefusesIt",
                     "weights: {v_ref: 1.5}",
                     "weights: {v_ref: 1.5, w_j: 0}",
                     kRun,
                     {"{S}: ", "ego.weights.w_j: "}},
        BadInputCase{"VMaxOf1e300AsPlanRefusesIt",
                     "v_max: 1.6",
                     "v_max: 1e300",
                     kRun,
                     {"{S}: ", "ego.limits.v_max: "}},
        BadInputCase{"HexadecimalDuration",
                     "duration: 1.0",
                     "duration: 0x10",
                     kRun,
                     {"{S}: ", "duration", "'0x10'", "decimal"}},
        BadInputCase{"OctalLookingDuration",
                     "duration: 1.0",
                     "duration: 010",
                     kRun,
                     {"{S}: ", "duration", "'010'"}},
        BadInputCase{"DuplicateKey",
                     "duration: 1.0",
                     "duration: 1.0\nduration: 2.0",
                     kRun,
                     {"{S}: ", "duration: key 'duration' given twice"}},
        BadInputCase{"SecondDocument",
                     "truth: walks_on",
                     "truth: walks_on\n---\nname: another",
                     kRun,
                     {"{S}: ", "a second YAML document"}},
        BadInputCase{"StrayCommaEndsWithASyntaxError",  // yaml-cpp's LoadAll never returned
                     "name: cli_crossing",
                     ",name: cli_crossing",
                     kRun,
                     {"{S}: ", "line 1, column 1", "unexpected ','"}},
        BadInputCase{"SceneWithANewlineGivesOneLine",
                     "scene: street",
                     "scene: \"street\\n\"",
                     kRun,
                     {"{S}: ", "scene", "street\\n"}},
        BadInputCase{"VescLatencyNan",
                     "",
                     "",
                     "run {S} --json {J} --vesc-latency nan",
                     {"--vesc-latency", "nan"}},
        BadInputCase{"VescLatencyInf",
                     "",
                     "",
                     "run {S} --json {J} --vesc-latency inf",
                     {"--vesc-latency", "inf"}},
        BadInputCase{"FpsInf", "", "", "run {S} --json {J} --fps inf", {"--fps", "inf"}},
        BadInputCase{"FpsNan", "", "", "run {S} --json {J} --fps nan", {"--fps", "nan"}},
        BadInputCase{"SeedNan", "", "", "run {S} --json {J} --seed nan", {"--seed", "nan"}},
        BadInputCase{"ShardNan", "", "", "sweep {S} --json {J} --shard nan/2", {"--shard nan/2"}},
        BadInputCase{"JsonAndLogOnOneFile",
                     "",
                     "",
                     "run {S} --json {J} --log {J}",
                     {"--log {J}: the same file as --json {J}"}},
        BadInputCase{"JsonAndClipOnOneFile",
                     "",
                     "",
                     "run {S} --json {J}.mp4 --clip {J}.mp4",
                     {"--clip {J}.mp4: the same file as --json {J}.mp4"}},
        BadInputCase{"MarginNaN", "", "", "run {S} --json {J} --margin nan", {"--margin nan"}},
        BadInputCase{"MarginInfinite", "", "", "run {S} --json {J} --margin inf", {"--margin inf"}},
        BadInputCase{
            "MarginNegative", "", "", "run {S} --json {J} --margin=-0.1", {"--margin -0.1"}},
        BadInputCase{
            "MarginNotANumber", "", "", "run {S} --json {J} --margin 0.1m", {"--margin 0.1m"}},
        BadInputCase{
            "SweepMarginNaN", "", "", "sweep {S} --json {J} --margin NaN", {"--margin NaN"}},
        // issue #18: every accepted number is plain decimal and one the run can use
        OptionCase("MarginHuge", "run {S} --json {J} --margin 1e13",
                   {"--margin 1e13: must be a number in [0, 5] (m)"}),
        OptionCase("MarginHex", "run {S} --json {J} --margin 0x10", {"--margin 0x10"}),
        OptionCase("MarginEmpty", "run {S} --json {J} --margin ''", {"--margin"}),
        OptionCase("SweepMarginHuge", "sweep {S} --json {J} --margin 6", {"--margin 6"}),
        OptionCase("SeedNegative", "run {S} --json {J} --seed=-1",
                   {"--seed: must be a whole number in 0..", "got '-1'"}),
        OptionCase("SeedHex", "run {S} --json {J} --seed 0x10", {"--seed", "0x10"}),
        OptionCase("SeedSpace", "run {S} --json {J} --seed ' 1'", {"--seed", "' 1'"}),
        OptionCase("SeedEmpty", "run {S} --json {J} --seed ''", {"--seed"}),
        OptionCase("VescLatencyHex", "run {S} --json {J} --vesc-latency 0x0",
                   {"--vesc-latency", "0x0"}),
        OptionCase("FpsHex", "run {S} --json {J} --fps 0x10", {"--fps", "0x10"}),
        OptionCase("AgentsNotUdp", "run {S} --json {J} --agents tcp:127.0.0.1:5600",
                   {"--agents tcp:127.0.0.1:5600", "udp:HOST:PORT"}),
        OptionCase("AgentsHostName", "run {S} --json {J} --agents udp:example.org:5600",
                   {"--agents udp:example.org:5600", "dotted IPv4"}),
        OptionCase("AgentsPortPast65535", "run {S} --json {J} --agents udp:127.0.0.1:65536",
                   {"--agents udp:127.0.0.1:65536", "PORT"}),
        OptionCase("AgentsEmpty", "run {S} --json {J} --agents ''", {"--agents", "udp:HOST:PORT"}),
        OptionCase("LocalisationNoPort", "run {S} --json {J} --localisation udp:127.0.0.1",
                   {"--localisation udp:127.0.0.1", "port"}),
        BadInputCase{"AgentMarginHuge",
                     "    type: pedestrian",
                     "    type: pedestrian\n    margin: 1e13",
                     kRun,
                     {"{S}: ", "agents[0].margin", "must be at most 5 m (scenario limit)"}},
        BadInputCase{
            "ExpectationTruthListKey",
            "duration: 1.0",
            "duration: 1.0\nexpectations:\n  - {truth: {[ped, x]: crosses}, collided: false}",
            "sweep {S} --json {J}",
            {"{S}: ", "expectations[0].truth: keys must be agent names"}},
        BadInputCase{"VescFirmwareUnsupported",
                     "",
                     "",
                     "run {S} --json {J} --vesc-firmware 7.01",
                     {"--vesc-firmware 7.01", "3.60 to 7.00"}},
        BadInputCase{"VescFirmwareMalformed",
                     "",
                     "",
                     "run {S} --json {J} --vesc-firmware 6.5",
                     {"--vesc-firmware 6.5", "as 6.05"}},
        BadInputCase{"SweepVescFirmwareTooOld",
                     "",
                     "",
                     "sweep {S} --json {J} --vesc-firmware 3.48",
                     {"--vesc-firmware 3.48"}},
        BadInputCase{"AgentMarginNegative",
                     "    type: pedestrian",
                     "    type: pedestrian\n    margin: -0.05",
                     kRun,
                     {"{S}: ", "agents[0].margin", ">= 0"}},
        BadInputCase{"ExpectationRatioNotPositive",
                     "duration: 1.0",
                     "duration: 1.0\nexpectations:\n  - planner: multi\n"
                     "    time_to_goal_vs: {planner: conservative, at_most_ratio: -1}",
                     "sweep {S} --json {J}",
                     {"{S}: ", "expectations[0].time_to_goal_vs.at_most_ratio", "> 0"}},
        BadInputCase{"ExpectationComparesWithAnUnknownPlanner",
                     "duration: 1.0",
                     "duration: 1.0\nexpectations:\n  - planner: multi\n"
                     "    time_to_goal_vs: {planner: bold, at_most_ratio: 0.9}",
                     "sweep {S} --json {J}",
                     {"{S}: ", "expectations[0].time_to_goal_vs.planner", "bold"}},
        BadInputCase{"ExpectationComparesWithItself",
                     "duration: 1.0",
                     "duration: 1.0\nexpectations:\n  - planner: multi\n"
                     "    time_to_goal_vs: {planner: multi, at_most_ratio: 0.9}",
                     "sweep {S} --json {J}",
                     {"{S}: ", "expectations[0].time_to_goal_vs.planner", "itself"}},
        BadInputCase{"ExpectationBrakeLimitNotANumber",
                     "duration: 1.0",
                     "duration: 1.0\nexpectations:\n  - max_brake_decel_at_least_mps2: hard",
                     "sweep {S} --json {J}",
                     {"{S}: ", "expectations[0].max_brake_decel_at_least_mps2", "number"}},
        BadInputCase{"ExpectationMisspeltStopped",
                     "duration: 1.0",
                     "duration: 1.0\nexpectations:\n  - stoped: true",
                     "sweep {S} --json {J}",
                     {"{S}: ", "expectations[0]", "did you mean 'stopped'"}},
        BadInputCase{"ExpectationAnyOfWithATruth",
                     "duration: 1.0",
                     "duration: 1.0\nexpectations:\n  - any_of:\n"
                     "      - {collided: true, truth: {ped: crosses}}",
                     "sweep {S} --json {J}",
                     {"{S}: ", "expectations[0].any_of[0].truth", "not to any_of"}},
        BadInputCase{"ExpectationAnyOfEmpty",
                     "duration: 1.0",
                     "duration: 1.0\nexpectations:\n  - any_of: []",
                     "sweep {S} --json {J}",
                     {"{S}: ", "expectations[0].any_of", "non-empty"}},
        BadInputCase{"MissingScenarioFile",
                     "",
                     "",
                     "run {S}.missing --json {J}",
                     {"{S}.missing: ", "cannot read"}}),
    [](const ::testing::TestParamInfo<BadInputCase>& info) { return info.param.name; });

// The README's main job: the car waits at rest for the pedestrian (min_speed_mps is about
// -2e-6 m/s as it settles), and the summary says 0.00, not -0.00.
TEST_F(TwinCliTest, TheMainJobsSummaryPrintsNoNegativeZero) {
  const CliRun r = Twin(
      "run " + Quote(ddp::test::SourceDir() / "models/scenarios/pedestrian_may_cross.yaml"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("speed         min 0.00 m/s"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("-0.00"), std::string::npos) << r.out;
}

// Outside inputs that never send: the run is paced in real time and, at the start timeout,
// stopped as a lost link is (the car braked) with exit 6, one line naming the input and the
// age, the metrics written with the input's counts.
TEST_F(TwinCliTest, AnOutsideInputThatNeverSendsStopsTheRunWithExit6) {
  struct Input {
    std::string option, name, noun;
  };
  for (const Input& in :
       {Input{"--agents", "agents", "track"}, Input{"--localisation", "localisation", "fix"}}) {
    SCOPED_TRACE(in.option);
    const fs::path json_file = dir_ / (in.name + ".json");
    const CliRun r = Twin("run " + Quote(Scenario("s.yaml", "duration: 1.0", "duration: 5.0")) +
                          " " + in.option + " udp:localhost:0 --json " + Quote(json_file));
    EXPECT_EQ(r.status, 6) << r.err;
    EXPECT_EQ(r.err.rfind("twin: " + in.name + " udp:127.0.0.1:", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(": no " + in.noun +
                         " in the first 2.00 s of the run (its start timeout) at 2.02 s "
                         "(brake commanded)\n"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.out.find(in.name + std::string(14 - in.name.size(), ' ') + "udp:127.0.0.1:"),
              std::string::npos)
        << r.out;
    const json m = json::parse(ReadAll(json_file));
    EXPECT_NEAR(m.at("sim_time_s").get<double>(), 2.02, 1e-9);
    EXPECT_GE(m.at("wall_time_s").get<double>(), 2.0) << "paced by the wall clock";
    const json& counts = m.at("external_inputs").at(in.name);
    EXPECT_EQ(counts.at("datagrams"), 0);
    EXPECT_EQ(counts.at("dropped").size(), kAllDropReasons.size());
    EXPECT_EQ(m.at("external_inputs").size(), 1u);
    // the estimate names an outside localisation instead of the twin's own
    EXPECT_EQ(
        m.at("estimate").get<std::string>().find("localisation from udp:") != std::string::npos,
        in.name == "localisation")
        << m.at("estimate");
  }
}

// The hang: an agent 1e20 m wide in the shipped oncoming_may_turn ran on inside
// MuJoCo's collision search; now it is refused at load, at once.
TEST_F(TwinCliTest, AHugeAgentInAShippedScenarioIsRefusedAtLoad) {
  std::string text =
      ReadAll(ddp::test::SourceDir() / "models/scenarios/oncoming_may_turn.yaml");
  const size_t at = text.find("size: [0.58, 0.31]");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 18, "size: [0.58, 1e20]");
  const fs::path file = dir_ / "huge.yaml";
  std::ofstream(file) << text;
  const CliRun r = Twin("run " + Quote(file));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err,
            "twin: " + file.string() +
                ": agents[0].size[1]: must lie in [0.02, 6] m (scenario limit), got 1e+20\n");
}

// The names in the test's directory, but the captured stdout and stderr.
std::set<std::string> Listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string n = e.path().filename().string();
    if (n != "stdout.txt" && n != "stderr.txt") names.insert(n);
  }
  return names;
}

// Outputs all or nothing (twin/io/output_files.h): each bad path is found before the run, exits 2
// with one line naming the option and the path, and leaves the folder as it was.
TEST_F(TwinCliTest, JsonOnAnExistingDirectoryExits2AndLeavesNoTemporary) {
  const fs::path scenario = Scenario("s.yaml");
  fs::create_directories(dir_ / "existing_dir");
  const CliRun r = Twin("run " + Quote(scenario) + " --json " + Quote(dir_ / "existing_dir"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err, "twin: --json " + (dir_ / "existing_dir").string() + ": is a directory\n");
  EXPECT_EQ(Listing(dir_), (std::set<std::string>{"s.yaml", "existing_dir"}));
  EXPECT_TRUE(fs::is_empty(dir_ / "existing_dir"));
}

TEST_F(TwinCliTest, ALogInAMissingFolderExits2AndWritesNoMetrics) {
  const fs::path scenario = Scenario("s.yaml");
  const CliRun r = Twin("run " + Quote(scenario) + " --json " + Quote(dir_ / "out.json") +
                        " --log " + Quote(dir_ / "nodir" / "x.jsonl"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--log " + (dir_ / "nodir" / "x.jsonl").string() + ": no directory"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(Listing(dir_), (std::set<std::string>{"s.yaml"}));
}

// --clip is one of the outputs: a bad --log stops the run before the clip or the metrics
TEST_F(TwinCliTest, ALogInAMissingFolderExits2AndWritesNeitherMetricsNorClip) {
  const fs::path scenario = Scenario("s.yaml");
  const CliRun r =
      Twin("run " + Quote(scenario) + " --json " + Quote(dir_ / "out.json") + " --clip " +
           Quote(dir_ / "c.mp4") + " --log " + Quote(dir_ / "nodir" / "y.jsonl"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--log " + (dir_ / "nodir" / "y.jsonl").string() + ": no directory"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(r.out, "") << "the run started";
  EXPECT_EQ(Listing(dir_), (std::set<std::string>{"s.yaml"}));
}

TEST_F(TwinCliTest, AGoodRunLeavesTheUsersTmpFileAlone) {
  const fs::path scenario = Scenario("s.yaml");
  std::ofstream(dir_ / "out.json.tmp") << "the user's";
  const CliRun r = Twin("run " + Quote(scenario) + " --json " + Quote(dir_ / "out.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(ReadAll(dir_ / "out.json.tmp"), "the user's");
  EXPECT_TRUE(json::parse(ReadAll(dir_ / "out.json")).is_object());
  EXPECT_EQ(Listing(dir_), (std::set<std::string>{"s.yaml", "out.json", "out.json.tmp"}));
}

// Robustness expectations (tests/twin/scenarios/): the sweep runs their perturbed cases after
// the scenarios as written, marks them in the truth column and in --json, and a failed one
// fails the sweep (exit 1) as any other expectation does.
TEST_F(TwinCliTest, SweepChecksRobustnessExpectationsUnderTheirPerturbation) {
  const fs::path dir = ddp::test::SourceDir() / "tests/twin/scenarios";
  const fs::path out = dir_ / "sweep.json";
  CliRun r = Twin("sweep " + Quote(dir / "rear_ended_stopped.yaml") + " --json " + Quote(out));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("collided at_fault goal    clear_m   ttc_s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("@ latency 0.1 s, speed x1.2  YES      no "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("6 passed, 0 failed"), std::string::npos) << r.out;
  const json runs = json::parse(ReadAll(out));
  ASSERT_EQ(runs.size(), 6U);  // 3 planners as written, 3 perturbed
  EXPECT_FALSE(runs[2].contains("perturbation"));
  EXPECT_EQ(runs[3].at("perturbation"), "latency 0.1 s, speed x1.2");
  EXPECT_EQ(runs[3].at("at_fault_collided"), false);
  EXPECT_EQ(runs[3].at("collided"), true);

  r = Twin("sweep " + Quote(dir / "crosser_hit_at_fault.yaml"));
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  // 2 truths x 3 planners, then most_likely under the latency (its one truth)
  EXPECT_NE(r.out.find("6 passed, 1 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("most_likely   ped=crosses @ latency 0.1 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("FAIL: at_fault_collided is true, expected false"), std::string::npos)
      << r.out;
}

TEST_F(TwinCliTest, SweepChecksItsOutputsBeforeRunning) {
  const fs::path scenario = Scenario("s.yaml");
  fs::create_directories(dir_ / "existing_dir");
  const CliRun r = Twin("sweep " + Quote(scenario) + " --json " + Quote(dir_ / "existing_dir"));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "") << "nothing ran";
  EXPECT_EQ(r.err, "twin: --json " + (dir_ / "existing_dir").string() + ": is a directory\n");
}

// The physics guard's last line: a run that goes unstable anyway exits 4 with one line that
// names the simulated time, and writes nothing. Made unstable through the models directory
// (found beside the binary): a copy of models/ with a scene whose wall, just ahead of the car,
// has an undamped contact stiffness of 1e9 N/m, far beyond what a 2 ms step integrates: the
// car bounces off at 1e5 m/s or more, which MuJoCo does not flag (no NaN) but the physics
// guard does (twin/world/physics_guard.h).
TEST_F(TwinCliTest, APhysicsBlowUpExits4NamingTheSimulatedTime) {
  const fs::path root = dir_ / "tree";
  fs::create_directories(root / "build" / "bin");
  fs::copy_file(ddp::test::BinDir() / "twin", root / "build" / "bin" / "twin");
  fs::copy(ddp::test::SourceDir() / "models", root / "models", fs::copy_options::recursive);
  std::string scene = ReadAll(root / "models" / "scenes" / "street.xml");
  const size_t end = scene.rfind("</worldbody>");
  ASSERT_NE(end, std::string::npos);
  scene.insert(end,
               "<geom name=\"wall\" type=\"box\" pos=\"2.3 -0.3 0.1\" size=\"0.05 0.5 0.1\" "
               "contype=\"1\" conaffinity=\"6\" solref=\"-1e9 0\"/>\n");
  std::ofstream(root / "models" / "scenes" / "stiff_wall.xml") << scene;
  std::string text = kScenario;
  text.replace(text.find("scene: street"), 13, "scene: stiff_wall");
  std::ofstream(dir_ / "s.yaml") << text;
  const fs::path json_file = dir_ / "m.json";
  const int status =
      ddp::test::RunProgram({(root / "build" / "bin" / "twin").string(), "run",
                             (dir_ / "s.yaml").string(), "--json", json_file.string()},
                            {dir_ / "o.txt", dir_ / "e.txt", {}, false});
  EXPECT_EQ(status, 4);
  const std::string err = ReadAll(dir_ / "e.txt");
  EXPECT_EQ(err.rfind("twin: physics went unstable at simulated t = ", 0), 0u) << err;
  EXPECT_NE(err.find(" s: the car moves at "), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_FALSE(fs::exists(json_file));
  // the report's exit status does not depend on --jobs (issue 18: 1 with 2 jobs, 4 with 1): a
  // child's failure comes back with its category and message
  std::string lines[2];
  for (const int jobs : {1, 2}) {
    const fs::path out = dir_ / ("report" + std::to_string(jobs));
    const int rc = ddp::test::RunProgram(
        {(root / "build" / "bin" / "twin").string(), "report", (dir_ / "s.yaml").string(),
         "--seeds", "1", "--no-plots", "--noise", "none", "--shift", "none", "--speed", "none",
         "--latency", "none", "--out", out.string(), "--jobs", std::to_string(jobs)},
        {dir_ / "o.txt", dir_ / "e.txt", {}, false});
    EXPECT_EQ(rc, 4) << jobs << " job(s): " << ReadAll(dir_ / "e.txt");
    const std::string report_err = ReadAll(dir_ / "e.txt");
    lines[jobs - 1] = report_err.substr(report_err.rfind("twin: "));
    EXPECT_EQ(lines[jobs - 1].rfind("twin: physics went unstable at simulated t = ", 0), 0u);
    EXPECT_FALSE(fs::exists(out)) << "made --out and left it";
  }
  EXPECT_EQ(lines[0], lines[1]);
}

// `--json X.yaml` replaced the scenario it ran; outputs inside other outputs' folders replaced
// media files (issue 18): exit 2 naming the option and the path, nothing written
TEST_F(TwinCliTest, NoOutputIsAnInputOrInsideAnotherOutputsFolder) {
  const fs::path scenario = Scenario("s.yaml");
  const std::string before = ReadAll(scenario);
  const CliRun on_input = Twin("run " + Quote(scenario) + " --json " + Quote(scenario));
  EXPECT_EQ(on_input.status, 2) << on_input.err;
  EXPECT_EQ(on_input.err, "twin: --json " + scenario.string() + ": is the scenario " +
                              scenario.string() + " (an output never replaces an input)\n");
  fs::create_symlink(scenario, dir_ / "link.json");
  EXPECT_EQ(Twin("sweep " + Quote(scenario) + " --json " + Quote(dir_ / "link.json")).status, 2);
  const fs::path car = ddp::test::SourceDir() / "models" / "car.yaml";
  const std::string car_before = ReadAll(car);
  const CliRun on_car = Twin("run " + Quote(scenario) + " --log " + Quote(car));
  EXPECT_EQ(on_car.status, 2) << on_car.err;
  EXPECT_NE(on_car.err.find("--log " + car.string() + ": is the car file"), std::string::npos)
      << on_car.err;
  EXPECT_EQ(ReadAll(car), car_before);
  fs::create_directories(dir_ / "media");
  const CliRun in_media = Twin("sweep " + Quote(scenario) + " --media " + Quote(dir_ / "media") +
                               " --json " + Quote(dir_ / "media" / "all.json"));
  EXPECT_EQ(in_media.status, 2) << in_media.err;
  EXPECT_NE(in_media.err.find("--media " + (dir_ / "media").string() + ": holds --json"),
            std::string::npos)
      << in_media.err;
  const CliRun in_frames = Twin("run " + Quote(scenario) + " --frames " + Quote(dir_ / "media") +
                                " --log " + Quote(dir_ / "media" / "log.jsonl"));
  EXPECT_EQ(in_frames.status, 2) << in_frames.err;
  EXPECT_NE(in_frames.err.find("--log"), std::string::npos) << in_frames.err;
  EXPECT_TRUE(fs::is_empty(dir_ / "media"));
  EXPECT_EQ(ReadAll(scenario), before);
  EXPECT_EQ(Listing(dir_), (std::set<std::string>{"s.yaml", "link.json", "media"}));
}

// a FIFO as the scenario hung in open (issue 18); a directory is no scenario either
TEST_F(TwinCliTest, AScenarioThatIsNotARegularFileExits2NamingIt) {
  const fs::path fifo = dir_ / "pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const CliRun r = Twin("run " + Quote(fifo));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err, "twin: " + fifo.string() + ": not a regular file (a FIFO)\n");
  const CliRun d = Twin("sweep " + Quote(dir_));
  EXPECT_EQ(d.status, 2) << d.err;
  EXPECT_EQ(d.err, "twin: " + dir_.string() + ": not a regular file (a directory)\n");
}

// two files with one name judged each other's relative expectations (issue 18)
TEST_F(TwinCliTest, ASweepOfTwoScenariosWithOneNameExits2NamingBoth) {
  const fs::path a = Scenario("a.yaml"), b = Scenario("b.yaml");
  const CliRun r = Twin("sweep " + Quote(a) + " " + Quote(b));
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "") << "nothing ran";
  EXPECT_NE(r.err.find(a.string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(b.string()), std::string::npos) << r.err;
}

bool IsNumberArray(const json& a, size_t n) {
  return a.is_array() && a.size() == n &&
         std::all_of(a.begin(), a.end(), [](const json& x) { return x.is_number(); });
}

TEST_F(TwinCliTest, GoodRunPrintsTheSummaryAndWritesMetricsAndLog) {
  const fs::path scenario = Scenario("good.yaml");
  const fs::path json_file = dir_ / "metrics.json", log_file = dir_ / "plans.jsonl";
  const CliRun r = Twin("run " + Quote(scenario) + " --planner multi --seed 3 --json " +
                        Quote(json_file) + " --log " + Quote(log_file));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");

  // the one-screen summary
  const long lines = std::count(r.out.begin(), r.out.end(), '\n');
  EXPECT_GE(lines, 5);
  EXPECT_LE(lines, 24) << r.out;
  for (const char* label : {"scenario      cli_crossing", "planner       multi",
                            "truth         ped=walks_on", "collided      no", "min clearance",
                            "goal          ", "planning      ", "time          "}) {
    EXPECT_NE(r.out.find(label), std::string::npos) << "summary lacks '" << label << "':\n"
                                                    << r.out;
  }

  // --json: every field of FORMATS.md §4 with its type
  const json m = json::parse(ReadAll(json_file));
  ASSERT_TRUE(m.is_object());
  EXPECT_EQ(m.at("scenario"), "cli_crossing");
  EXPECT_EQ(m.at("planner"), "multi");
  EXPECT_EQ(m.at("truth"), json({{"ped", "walks_on"}}));
  EXPECT_TRUE(m.at("collided").is_boolean());
  EXPECT_TRUE(m.at("first_collision_s").is_null() || m.at("first_collision_s").is_number());
  EXPECT_EQ(m.at("first_collision_s").is_null(), !m.at("collided").get<bool>());
  for (const char* f : {"min_clearance_m", "progress_m", "min_speed_mps", "max_decel_mps2",
                        "rms_jerk_mps3", "sim_time_s", "wall_time_s"}) {
    EXPECT_TRUE(m.at(f).is_number()) << f << " = " << m.at(f);
  }
  EXPECT_TRUE(m.at("reached_goal").is_boolean());
  EXPECT_TRUE(m.at("time_to_goal_s").is_null() || m.at("time_to_goal_s").is_number());
  EXPECT_EQ(m.at("time_to_goal_s").is_null(), !m.at("reached_goal").get<bool>());
  const json& plan_ms = m.at("plan_ms");
  ASSERT_TRUE(plan_ms.is_object());
  for (const char* f : {"median", "p95", "max"}) EXPECT_TRUE(plan_ms.at(f).is_number()) << f;
  EXPECT_LE(plan_ms.at("median").get<double>(), plan_ms.at("p95").get<double>());
  EXPECT_LE(plan_ms.at("p95").get<double>(), plan_ms.at("max").get<double>());
  for (const char* f : {"cycles", "fallbacks", "emergencies"}) {
    EXPECT_TRUE(m.at(f).is_number_integer()) << f << " = " << m.at(f);
  }
  EXPECT_NEAR(m.at("sim_time_s").get<double>(), 1.0, 1e-9);
  EXPECT_EQ(m.at("cycles"), 10);  // 1 s at 10 Hz
  EXPECT_EQ(m.at("seed"), 3);
  EXPECT_FALSE(fs::exists(json_file.string() + ".tmp"));

  // --log: one JSON line per planning cycle, each a plan of FORMATS.md §2
  std::ifstream log(log_file);
  std::string line;
  int n = 0;
  double last_t = -1.0;
  while (std::getline(log, line)) {
    SCOPED_TRACE("log line " + std::to_string(n + 1));
    const json p = json::parse(line);
    ++n;
    ASSERT_TRUE(p.is_object());
    const std::string status = p.at("status");
    EXPECT_TRUE(status == "ok" || status == "fallback" || status == "emergency") << status;
    EXPECT_EQ(p.at("planner"), "multi");
    EXPECT_DOUBLE_EQ(p.at("dt").get<double>(), 0.1);
    ASSERT_TRUE(p.at("steps").is_number_integer());
    const int steps = p.at("steps");
    EXPECT_EQ(steps, 50);
    ASSERT_TRUE(p.at("decision_step").is_number_integer());
    EXPECT_GE(p.at("decision_step").get<int>(), 0);
    EXPECT_LE(p.at("decision_step").get<int>(), steps);
    EXPECT_TRUE(p.at("cost").is_number());
    const json& stats = p.at("stats");
    EXPECT_TRUE(stats.at("basins").is_array());
    EXPECT_TRUE(stats.at("problems").is_number_integer());
    EXPECT_TRUE(stats.at("qp_solves").is_number_integer());
    EXPECT_TRUE(stats.at("solve_ms").is_number());
    const json& branches = p.at("branches");
    ASSERT_TRUE(branches.is_array());
    if (status == "ok") {
      EXPECT_EQ(branches.size(), 2u) << "multi: one branch per future";
    }
    ASSERT_FALSE(branches.empty());
    for (const json& b : branches) {
      EXPECT_TRUE(b.at("future").is_string());
      EXPECT_TRUE(b.at("probability").is_number());
      ASSERT_TRUE(b.at("decisions").is_array());
      const bool dropped = b.contains("dropped") && b.at("dropped") == true;
      for (const json& d : b.at("decisions")) {
        // plan.h: "none" only in fallback, emergency and dropped branches
        const std::set<std::string> sides = status == "ok" && !dropped
                                                ? std::set<std::string>{"before", "after"}
                                                : std::set<std::string>{"before", "after", "none"};
        EXPECT_TRUE(d.is_string() && sides.count(d.get<std::string>())) << d;
      }
      const size_t n1 = static_cast<size_t>(steps) + 1;
      EXPECT_TRUE(IsNumberArray(b.at("s"), n1));
      EXPECT_TRUE(IsNumberArray(b.at("v"), n1));
      EXPECT_TRUE(IsNumberArray(b.at("a"), n1));
      EXPECT_TRUE(IsNumberArray(b.at("j"), n1 - 1));
    }
    // the twin's own field: the cycle's sim time
    ASSERT_TRUE(p.at("t").is_number());
    EXPECT_GT(p.at("t").get<double>(), last_t);
    last_t = p.at("t");
  }
  EXPECT_EQ(n, m.at("cycles").get<int>());
  EXPECT_FALSE(fs::exists(log_file.string() + ".tmp"));
}

// ---- issue #18: the real car stops on every way out. `twin run --bridge serial:PTY` against a
// stand-in VESC on the pty's master in this process (bridge::VescFirmwareModel), the twin a
// child process started without a shell.

// What a stand-in VESC saw of one run.
struct StandInRun {
  int status = -1;                ///< the exit status; -1 if the process did not exit by itself
  double wall_s = 0.0;            ///< from start to exit
  bridge::VescMotorCommand last;  ///< the motor command in force once it exited
  std::string err;
};

// Starts build/bin/twin with `args` (stdout, stderr into files in `dir`), the stop signals at
// their default disposition and unblocked, whatever the test runner set.
pid_t SpawnTwin(const std::vector<std::string>& args, const fs::path& dir) {
  const std::string twin = (ddp::test::BinDir() / "twin").string();
  const std::string out = (dir / "stdout.txt").string(), err = (dir / "stderr.txt").string();
  std::vector<char*> argv{const_cast<char*>(twin.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults, none;
  sigemptyset(&defaults);
  for (const int signo : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaddset(&defaults, signo);
  sigemptyset(&none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  pid_t pid = -1;
  const int failed = posix_spawn(&pid, twin.c_str(), &files, &attr, argv.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&files);
  return failed == 0 ? pid : -1;
}

// Runs `twin run SCENARIO --bridge serial:PTY args...` against a stand-in VESC of `release`
// reporting `erpm`; `signo` (0: none) is sent once the twin drives (the first SET_RPM), and
// then too the kill switch set if `kill_switch`.
StandInRun RunAgainstStandIn(const fs::path& scenario, const std::vector<std::string>& args,
                             std::int32_t erpm, int signo, const fs::path& dir,
                             bridge::VescRelease release = {5, 2}, bool kill_switch = false) {
  bridge::PtyTransport far_end;
  bridge::VescFirmwareModel vesc(far_end, bridge::VescFirmwareOptions::ForRelease(release));
  bridge::VescValues values;
  values.erpm = erpm;
  values.input_voltage = 11.1;
  vesc.SetValues(values);
  std::vector<std::string> all{"run", scenario.string(), "--bridge",
                               "serial:" + far_end.slave_path()};
  all.insert(all.end(), args.begin(), args.end());
  const auto t0 = std::chrono::steady_clock::now();
  const auto seconds = [t0] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  StandInRun r;
  const pid_t pid = SpawnTwin(all, dir);
  if (pid < 0) return r;
  bool sent = signo == 0, exited = false;
  int raw = 0;
  while (!exited && seconds() < 60.0) {
    far_end.WaitReadable(0.002);
    vesc.Service(seconds());
    const bool driving = vesc.command().mode == bridge::VescControlMode::kRpm;
    if (!sent && driving) sent = ::kill(pid, signo) == 0;
    if (kill_switch && driving) vesc.SetKillSwitch(true);
    exited = ::waitpid(pid, &raw, WNOHANG) == pid;
  }
  if (!exited) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &raw, 0);
  }
  r.wall_s = seconds();
  // the frames written just before it exited
  far_end.WaitReadable(0.05);
  vesc.Service(seconds());
  r.status = exited && WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.last = vesc.command();
  r.err = ReadAll(dir / "stderr.txt");
  return r;
}

// A stop signal during a serial run used to end the process on the spot, the car driving on
// its last SET_RPM: now the car gets SET_CURRENT_BRAKE within a tick, the metrics are written
// as for a lost link, and the status is 128 + the signal's number.
TEST_F(TwinCliTest, AStopSignalDuringASerialRunBrakesTheCarAndWritesTheMetrics) {
  const fs::path scenario = Scenario("s.yaml", "duration: 1.0", "duration: 4.0");
  for (const int signo : {SIGTERM, SIGINT}) {
    const std::string name = signo == SIGTERM ? "SIGTERM" : "SIGINT";
    SCOPED_TRACE(name);
    const fs::path json_file = dir_ / (name + ".json");
    const StandInRun r =
        RunAgainstStandIn(scenario, {"--json", json_file.string()}, 4614, signo, dir_);
    EXPECT_EQ(r.status, 128 + signo) << r.err;
    EXPECT_EQ(r.last, (bridge::VescMotorCommand{bridge::VescControlMode::kCurrentBrake, 20.0}));
    EXPECT_EQ(r.err.rfind("twin: stopped by " + name + " at ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(" s (brake commanded)\n"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    ASSERT_TRUE(fs::exists(json_file));
    const json m = json::parse(ReadAll(json_file));
    EXPECT_EQ(m.at("link_lost"), "stopped by " + name);
    EXPECT_LT(m.at("sim_time_s").get<double>(), 3.0);  // ended early
  }
}

// A serial run without --realtime used to run lock-step: 16 s of scenario in 0.3 s, a burst of
// frames at the controller. The real car is always paced by the wall clock.
TEST_F(TwinCliTest, ASerialRunIsPacedInRealTimeWithoutRealtime) {
  const fs::path json_file = dir_ / "m.json";
  const StandInRun r =
      RunAgainstStandIn(Scenario("s.yaml"), {"--json", json_file.string()}, 4614, 0, dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_GE(r.wall_s, 0.95);  // the scenario's 1 s of simulated time
  const json m = json::parse(ReadAll(json_file));
  EXPECT_NEAR(m.at("sim_time_s").get<double>(), 1.0, 1e-9);
  EXPECT_GE(m.at("wall_time_s").get<double>(), 0.95);
}

// One valid-CRC GET_VALUES reply of ERPM 2³¹ − 1 used to end the run with exit 4 (physics
// went unstable) or 2 (ego.v out of range) and no metrics: impossible replies are rejected,
// and five in a row are a lost link, exit 3 with the metrics written.
TEST_F(TwinCliTest, ImpossibleOdometryRepliesEndASerialRunAsALostLink) {
  const fs::path json_file = dir_ / "m.json";
  const StandInRun r = RunAgainstStandIn(Scenario("s.yaml"), {"--json", json_file.string()},
                                         std::numeric_limits<std::int32_t>::max(), 0, dir_);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("GET_VALUES replies in a row beyond the car's speed or acceleration"),
            std::string::npos)
      << r.err;
  const json m = json::parse(ReadAll(json_file));
  EXPECT_NE(m.at("link_lost").get<std::string>().find("beyond the car's speed"), std::string::npos);
  EXPECT_EQ(r.last, (bridge::VescMotorCommand{bridge::VescControlMode::kCurrentBrake, 20.0}));
}

// ---- issue #20: VESC firmware 5.03 – 7.00.

// The twin's emulator as an old and a new release, each behind a real pseudo-terminal
// (`--bridge pty --vesc-firmware`): the same run as the default in-memory one.
TEST_F(TwinCliTest, TheEmulatorAsEachReleaseDrivesThroughAPty) {
  const fs::path scenario = Scenario("s.yaml");
  const fs::path base_json = dir_ / "memory.json";
  const CliRun base = Twin("run " + Quote(scenario) + " --json " + Quote(base_json));
  ASSERT_EQ(base.status, 0) << base.err;
  const json expected = json::parse(ReadAll(base_json));
  for (const char* release : {"3.60", "5.02", "5.03", "6.00", "6.05", "7.00"}) {
    SCOPED_TRACE(release);
    const fs::path json_file = dir_ / (std::string(release) + ".json");
    const CliRun r = Twin("run " + Quote(scenario) + " --bridge pty --vesc-firmware " + release +
                          " --json " + Quote(json_file));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.err, "");
    const json m = json::parse(ReadAll(json_file));
    EXPECT_EQ(m.at("bridge"), "pty");
    EXPECT_TRUE(m.at("link_lost").is_null());
    EXPECT_FALSE(m.contains("controller_stop"));
    for (const char* same : {"collided", "reached_goal", "cycles"}) {
      EXPECT_EQ(m.at(same), expected.at(same)) << same;
    }
    EXPECT_NEAR(m.at("progress_m").get<double>(), expected.at("progress_m").get<double>(), 0.01);
  }
}

// A real 5.03 or 6.05 VESC on the serial path (a stand-in of that release on a pty's far end):
// the run drives to its end.
TEST_F(TwinCliTest, ASerialRunDrivesA503And605Vesc) {
  for (const bridge::VescRelease release : {bridge::VescRelease{5, 3}, bridge::VescRelease{6, 5}}) {
    SCOPED_TRACE(release.ToString());
    const fs::path json_file = dir_ / "m.json";
    const StandInRun r = RunAgainstStandIn(Scenario("s.yaml"), {"--json", json_file.string()}, 4614,
                                           0, dir_, release);
    ASSERT_EQ(r.status, 0) << r.err;
    const json m = json::parse(ReadAll(json_file));
    EXPECT_TRUE(m.at("link_lost").is_null());
  }
}

// A 6.05 VESC whose kill switch goes on once the car drives: the status byte says so, the car
// is told to brake, the run ends with exit 5 and one line, the metrics written.
TEST_F(TwinCliTest, AControllersKillSwitchEndsASerialRunWithExit5) {
  const fs::path json_file = dir_ / "m.json";
  const StandInRun r = RunAgainstStandIn(Scenario("s.yaml", "duration: 1.0", "duration: 4.0"),
                                         {"--json", json_file.string()}, 4614, 0, dir_,
                                         bridge::VescRelease{6, 5}, true);
  EXPECT_EQ(r.status, 5) << r.err;
  EXPECT_EQ(r.err.rfind("twin: the controller stopped the car at ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("its kill switch active (brake commanded)\n"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const json m = json::parse(ReadAll(json_file));
  EXPECT_EQ(m.at("controller_stop"), "kill switch");
  EXPECT_NE(m.at("link_lost").get<std::string>().find("kill switch"), std::string::npos);
  EXPECT_LT(m.at("sim_time_s").get<double>(), 3.0);  // ended early
}

}  // namespace
}  // namespace ddp::twin
