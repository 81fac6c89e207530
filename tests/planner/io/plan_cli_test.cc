// The `plan` command line: bad input of every class of interfaces.md §1 gives exit status 2 and
// one line on stderr naming the field, and nothing on stdout.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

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
  const std::string cmd =
      std::string(DDPLAN_BIN_DIR) + "/plan " + extra + " " + in + " >" + out + " 2>" + err;
  const int raw = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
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

TEST(PlanCliTest, MissingFileAndBadOptions) {
  const std::string cmd = std::string(DDPLAN_BIN_DIR) + "/plan /nonexistent.json 2>/dev/null";
  const int raw = std::system(cmd.c_str());
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  EXPECT_EQ(RunPlan(kGood, "--solver nope").status, 2);
  EXPECT_EQ(RunPlan(kGood, "--pairing sometimes").status, 2);
}

}  // namespace
