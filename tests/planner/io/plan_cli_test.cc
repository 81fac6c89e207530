// The `plan` command line: bad input of every class of FORMATS.md §1 gives exit status 2 and
// one line on stderr naming the field, and nothing on stdout.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "planner/core/input_limits.h"
#include "tests/spawn_program.h"
#include "tests/test_paths.h"

namespace {

using namespace ddp::planner;

struct CliRun {
  int status = -1;
  std::string out, err;
};

CliRun RunPlan(const std::string& problem_text, const std::string& extra = "") {
  static int counter = 0;
  const std::string dir = ::testing::TempDir();
  // ctest runs tests in parallel processes: the pid keeps their files apart
  const std::string in =
      dir + "/plan_cli_" + std::to_string(::getpid()) + "_" + std::to_string(++counter) + ".json";
  const std::string out = in + ".out", err = in + ".err";
  std::ofstream(in) << problem_text;
  std::vector<std::string> argv = {(ddp::test::BinDir() / "plan").string()};
  for (std::string& w : ddp::test::SplitWords(extra)) argv.push_back(std::move(w));
  argv.push_back(in);
  CliRun r;
  r.status = ddp::test::RunProgram(argv, {out, err, {}, false});
  std::stringstream so, se;
  so << std::ifstream(out).rdbuf();
  se << std::ifstream(err).rdbuf();
  r.out = so.str();
  r.err = se.str();
  return r;
}

const char* kGood = R"({
  "dt": 0.1, "steps": 30,
  "ego": {"s": 0.0, "v": 1.5, "a": 0.0},
  "limits": {"v_max": 3.0, "a_min": -3.0, "a_max": 2.0, "j_min": -10.0, "j_max": 10.0},
  "planner": "multi",
  "decision": {"mode": "search", "reveal_time": 1.0},
  "futures": [
    {"name": "walks_on", "probability": 0.8, "obstacles": []},
    {"name": "crosses", "probability": 0.2, "obstacles": [
      {"agent": "ped", "t0": 1.0, "t1": 3.0, "s_lo": 4.0, "s_hi": 5.0},
      {"agent": "car", "samples": [[0.0, 20.0, 20.6], [3.0, 24.5, 25.1]]}]}]})";

nlohmann::json Good() { return nlohmann::json::parse(kGood); }

void ExpectBadInput(const std::string& text, const std::string& field) {
  const CliRun r = RunPlan(text);
  EXPECT_EQ(r.status, 2) << text;
  EXPECT_TRUE(r.out.empty()) << "partial output: " << r.out;
  EXPECT_NE(r.err.find(field), std::string::npos) << "stderr: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

TEST(PlanCliTest, PrintsAPlanForAGoodProblem) {
  const CliRun r = RunPlan(kGood);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json plan = nlohmann::json::parse(r.out);
  EXPECT_EQ(plan["status"], "ok");
  EXPECT_EQ(plan["branches"].size(), 2u);
  EXPECT_EQ(plan["branches"][0]["s"].size(), 31u);
  EXPECT_EQ(plan["branches"][0]["j"].size(), 30u);
}

TEST(PlanCliTest, UnparsableJson) { ExpectBadInput("{\"dt\": 0.1,", "(document)"); }

TEST(PlanCliTest, MissingField) {
  for (const char* key : {"dt", "steps", "ego", "limits", "futures"}) {
    nlohmann::json p = Good();
    p.erase(key);
    ExpectBadInput(p.dump(), key);
  }
  nlohmann::json p = Good();
  p["limits"].erase("a_min");
  ExpectBadInput(p.dump(), "limits.a_min");
  p = Good();
  p["futures"][1]["obstacles"][0].erase("s_hi");
  ExpectBadInput(p.dump(), "futures[1].obstacles[0].s_hi");
}

TEST(PlanCliTest, MistypedField) {
  nlohmann::json p = Good();
  p["dt"] = "0.1";
  ExpectBadInput(p.dump(), "dt");
  p = Good();
  p["steps"] = 2.5;
  ExpectBadInput(p.dump(), "steps");
  p = Good();
  p["futures"][0]["name"] = 3;
  ExpectBadInput(p.dump(), "futures[0].name");
  p = Good();
  p["planner"] = "bold";
  ExpectBadInput(p.dump(), "planner");
}

TEST(PlanCliTest, NanAndInfinity) {
  // JSON has no NaN literal and overflowing numbers do not parse
  std::string t = kGood;
  t.replace(t.find("\"v\": 1.5"), 8, "\"v\": NaN");
  ExpectBadInput(t, "(document)");
  t = kGood;
  t.replace(t.find("\"s\": 0.0"), 8, "\"s\": 1e999");
  ExpectBadInput(t, "(document)");
}

TEST(PlanCliTest, MagnitudesBeyondAnyCar) {
  nlohmann::json p = Good();
  p["weights"] = {{"v_ref", 1e300}};
  ExpectBadInput(p.dump(), "weights.v_ref");
}

TEST(PlanCliTest, NonPositiveDt) {
  nlohmann::json p = Good();
  p["dt"] = 0.0;
  ExpectBadInput(p.dump(), "dt");
  p["dt"] = -0.1;
  ExpectBadInput(p.dump(), "dt");
}

TEST(PlanCliTest, StepsOutOfRange) {
  nlohmann::json p = Good();
  p["steps"] = 0;
  ExpectBadInput(p.dump(), "steps");
  p["steps"] = 1001;
  ExpectBadInput(p.dump(), "steps");
}

TEST(PlanCliTest, ProbabilitiesThatDoNotSumToOne) {
  nlohmann::json p = Good();
  p["futures"][0]["probability"] = 0.7;
  ExpectBadInput(p.dump(), "futures");
  p["futures"][0]["probability"] = 1.2;
  ExpectBadInput(p.dump(), "futures[0].probability");
}

TEST(PlanCliTest, SLoAboveSHi) {
  nlohmann::json p = Good();
  p["futures"][1]["obstacles"][0]["s_lo"] = 6.0;
  ExpectBadInput(p.dump(), "futures[1].obstacles[0].s_lo");
  p = Good();
  p["futures"][1]["obstacles"][1]["samples"][0] = {0.0, 21.0, 20.0};
  ExpectBadInput(p.dump(), "futures[1].obstacles[1].samples[0]");
}

TEST(PlanCliTest, UnsortedSamples) {
  nlohmann::json p = Good();
  p["futures"][1]["obstacles"][1]["samples"][1][0] = 0.0;
  ExpectBadInput(p.dump(), "futures[1].obstacles[1].samples[1]");
}

// Issue #12: the option was accepted and the 20 % future silently dropped.
TEST(PlanCliTest, OptionsRejectNanAndInfinityNamingTheOption) {
  for (const char* bad : {"nan", "inf", "-inf", "1e999"}) {
    const CliRun r = RunPlan(kGood, std::string("--probability-floor ") + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("--probability-floor"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_EQ(RunPlan(kGood, "--probability-floor 0").status, 0);
  EXPECT_EQ(RunPlan(kGood, "--basin-cap 256 --max-problems 64").status, 0);
}

// Issue #18: --basin-cap 4096 ran past 280 s and 1.3 GB, --max-problems 256 47 s, beyond the
// README's worst case; both are capped at four times their defaults.
TEST(PlanCliTest, IntegerOptionsAreCappedSoTheDocumentedWorstCaseHolds) {
  for (const char* bad : {"--basin-cap 257", "--basin-cap 4096", "--max-problems 65",
                          "--max-problems 256", "--basin-cap 0"}) {
    const CliRun r = RunPlan(kGood, bad);
    EXPECT_EQ(r.status, 2) << bad;
    const std::string option = std::string(bad).substr(0, std::string(bad).find(' '));
    EXPECT_NE(r.err.find(option + ": must be a whole number in 1.."), std::string::npos) << r.err;
  }
}

// Issue #18: numbers on the command line are plain decimal like the YAML's: "0x10" was 16,
// " 0.5" and "0.5 " were read, "" was "not given".
TEST(PlanCliTest, OptionNumbersArePlainDecimal) {
  for (const char* bad : {"0x1", "' 0.5'", "'0.5 '", "1e-400", "+0x0"}) {
    const CliRun r = RunPlan(kGood, std::string("--probability-floor ") + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--probability-floor: must be a finite number in [0, 1]"),
              std::string::npos)
        << r.err;
  }
  // an empty value is an error naming the option (CLI11's own "1 required ... missing")
  const CliRun empty = RunPlan(kGood, "--probability-floor ''");
  EXPECT_EQ(empty.status, 2);
  EXPECT_NE(empty.err.find("--probability-floor"), std::string::npos) << empty.err;
  for (const char* bad : {"0x10", "' 8'", "''", "8.0", "1e1", "-1", "010"}) {
    const CliRun r = RunPlan(kGood, std::string("--basin-cap ") + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find("--basin-cap"), std::string::npos) << r.err;
  }
  EXPECT_EQ(RunPlan(kGood, "--probability-floor .5e-2 --basin-cap 8").status, 0);
}

// Issue #18: a file name with control characters is shown escaped, so the message stays one
// line and cannot write terminal escapes; so is the JSON's own text.
TEST(PlanCliTest, NamesInMessagesAreEscaped) {
  const std::string err = ::testing::TempDir() + "/plan_cli_escape_" + std::to_string(::getpid());
  // the raw ESC and newline inside sh's single quotes reach `plan` as they are
  const std::string cmd = (ddp::test::BinDir() / "plan").string() +
                          " '/nonexistent/\033[31mred\nx.json' >/dev/null 2>" + err;
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  std::stringstream se;
  se << std::ifstream(err).rdbuf();
  EXPECT_EQ(se.str(), "plan: /nonexistent/\\x1b[31mred\\nx.json: cannot open file\n");
  nlohmann::json p = Good();
  p["futures"][0]["name"] = "a\033b";
  p["futures"][1]["name"] = "a\033b";
  const CliRun r = RunPlan(p.dump());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("futures[1].name: future 'a\\x1bb' is named twice"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find('\033'), std::string::npos) << r.err;
}

// The library's field paths are mapped back to the document's for both obstacle forms.
TEST(PlanCliTest, ValidationNamesTheDocumentsField) {
  nlohmann::json p = Good();
  p["futures"][1]["obstacles"][1]["samples"][0][2] = 2e12;
  ExpectBadInput(p.dump(), "futures[1].obstacles[1].samples[0][2]:");
  p = Good();
  p["futures"][1]["obstacles"][0]["t0"] = -2e12;
  ExpectBadInput(p.dump(), "futures[1].obstacles[0].t0:");
  p = Good();
  p["weights"] = {{"w_j", 0}};  // what the twin accepted
  ExpectBadInput(p.dump(), "weights.w_j:");
  p = Good();
  p["limits"]["v_max"] = 1e300;
  ExpectBadInput(p.dump(), "limits.v_max:");
}

// Size limits (planner/core/input_limits.h): just inside works, just outside exits 2 naming
// the limit. The library-level limits are in tests/planner/core/problem_validation_test.cc.
TEST(PlanCliTest, InputBytesAreLimitedBeforeParsing) {
  std::string inside = kGood;
  inside.append(kMaxProblemBytes - inside.size(), ' ');
  const CliRun ok = RunPlan(inside);
  EXPECT_EQ(ok.status, 0) << ok.err;
  const CliRun big = RunPlan(inside + " ");
  EXPECT_EQ(big.status, 2);
  EXPECT_NE(big.err.find("kMaxProblemBytes"), std::string::npos) << big.err;
  // an endless input is refused after kMaxProblemBytes + 1 bytes (issue #12: 2.6 GB in 5 s)
  EXPECT_EQ(ddp::test::RunProgram({(ddp::test::BinDir() / "plan").string(), "/dev/zero"}), 2);
}

TEST(PlanCliTest, NestingDepthIsLimitedBeforeParsing) {
  // the document is level 1; "extra" adds kMaxJsonDepth - 1 levels ("[" in strings do not count)
  auto nested = [](int levels) {
    nlohmann::json p = Good();
    nlohmann::json deep = "[[[";
    for (int i = 0; i < levels; ++i) deep = nlohmann::json::array({deep});
    p["extra"] = deep;
    return p.dump();
  };
  // within the depth limit the document is parsed: what stops it is the key "extra", which
  // the format does not know (issue #18), not the nesting
  const CliRun ok = RunPlan(nested(kMaxJsonDepth - 1));
  EXPECT_EQ(ok.status, 2);
  EXPECT_NE(ok.err.find(": extra: unknown key"), std::string::npos) << ok.err;
  const CliRun deep = RunPlan(nested(kMaxJsonDepth));
  EXPECT_EQ(deep.status, 2);
  EXPECT_NE(deep.err.find("kMaxJsonDepth"), std::string::npos) << deep.err;
}

void ExpectLimit(const nlohmann::json& inside, const nlohmann::json& outside, const char* field,
                 const char* limit) {
  const CliRun ok = RunPlan(inside.dump());
  EXPECT_EQ(ok.status, 0) << ok.err;
  const CliRun bad = RunPlan(outside.dump());
  EXPECT_EQ(bad.status, 2);
  EXPECT_TRUE(bad.out.empty());
  EXPECT_NE(bad.err.find(std::string(field) + ": has"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find(limit), std::string::npos) << bad.err;
}

TEST(PlanCliTest, FuturesAreLimited) {
  auto with = [](int m) {
    nlohmann::json p = Good();
    nlohmann::json futures = nlohmann::json::array();
    for (int i = 0; i < m; ++i) {
      futures.push_back({{"name", "f" + std::to_string(i)}, {"probability", 1.0 / m}});
    }
    p["futures"] = futures;
    return p;
  };
  ExpectLimit(with(kMaxFutures), with(kMaxFutures + 1), "futures", "kMaxFutures");
}

// Issue #12's free road: copies of an obstacle beyond the horizon. Within the limit they cost
// the basin search nothing (one basin, nothing cut); the issue's 20,000 are over it.
TEST(PlanCliTest, ObstaclesPerFutureAreLimitedAndIrrelevantOnesCostNothing) {
  auto with = [](int n) {
    nlohmann::json p = nlohmann::json::parse(R"({"dt": 0.1, "steps": 50,
      "ego": {"s": 0, "v": 2, "a": 0},
      "limits": {"v_max": 3.0, "a_min": -3.0, "a_max": 2.0, "j_min": -10.0, "j_max": 10.0},
      "futures": [{"name": "free", "probability": 1}]})");
    const nlohmann::json late = {{"t0", 100}, {"t1", 101}, {"s_lo", 1}, {"s_hi", 2}};
    p["futures"][0]["obstacles"] = nlohmann::json::array();
    for (int i = 0; i < n; ++i) p["futures"][0]["obstacles"].push_back(late);
    return p;
  };
  const CliRun r = RunPlan(with(kMaxObstaclesPerFuture).dump());
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json plan = nlohmann::json::parse(r.out);
  EXPECT_EQ(plan["status"], "ok");
  EXPECT_EQ(plan["stats"]["basins"][0], 1);
  EXPECT_EQ(plan["stats"]["basins_cut"][0], 0);
  ExpectLimit(with(kMaxObstaclesPerFuture), with(kMaxObstaclesPerFuture + 1),
              "futures[0].obstacles", "kMaxObstaclesPerFuture");
  const CliRun issue = RunPlan(with(20000).dump());
  EXPECT_EQ(issue.status, 2);
  EXPECT_NE(issue.err.find("kMaxObstaclesPerFuture"), std::string::npos) << issue.err;
}

TEST(PlanCliTest, SamplesPerBandAreLimited) {
  auto with = [](int n) {
    nlohmann::json p = Good();
    nlohmann::json samples = nlohmann::json::array();
    for (int i = 0; i < n; ++i) samples.push_back({0.001 * i, 20.0, 20.6});
    p["futures"][1]["obstacles"][1]["samples"] = samples;
    return p;
  };
  ExpectLimit(with(kMaxSamplesPerBand), with(kMaxSamplesPerBand + 1),
              "futures[1].obstacles[1].samples", "kMaxSamplesPerBand");
}

// a FIFO as the problem hung in open (issue 18); a directory is no problem file either
TEST(PlanCliTest, AProblemThatIsNotARegularFileExits2NamingIt) {
  const std::string dir = ::testing::TempDir() + "/plan_kinds_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string fifo = dir + "/pipe.json", err = dir + "/err.txt";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string plan = (ddp::test::BinDir() / "plan").string();
  EXPECT_EQ(ddp::test::RunProgram({plan, fifo}, {{}, err, {}, false}), 2);
  EXPECT_EQ(ddp::test::FileText(err), "plan: " + fifo + ": not a regular file (a FIFO)\n");
  EXPECT_EQ(ddp::test::RunProgram({plan, dir}, {{}, err, {}, false}), 2);
  EXPECT_EQ(ddp::test::FileText(err), "plan: " + dir + ": not a regular file (a directory)\n");
  std::filesystem::remove_all(dir);
}

TEST(PlanCliTest, MissingFileAndBadOptions) {
  EXPECT_EQ(ddp::test::RunProgram({(ddp::test::BinDir() / "plan").string(), "/nonexistent.json"}),
            2);
  EXPECT_EQ(RunPlan(kGood, "--solver nope").status, 2);
  EXPECT_EQ(RunPlan(kGood, "--pairing sometimes").status, 2);
}

}  // namespace
