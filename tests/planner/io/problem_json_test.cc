#include "planner/io/problem_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

#include "tests/test_paths.h"

// The parser's contract (FORMATS.md §1, README "The planner CLI"): every field read into
// its place, the documented defaults, and each error naming the field by its JSON path. What
// `plan` makes of an error (exit 2, one line) is tests/planner/io/plan_cli_test.cc's.

namespace ddp::planner {
namespace {

using nlohmann::json;

json Minimal() {
  return json::parse(R"({
    "dt": 0.1, "steps": 30,
    "ego": {"s": 1.0, "v": 1.5, "a": -0.5},
    "limits": {"v_max": 3.0, "a_min": -3.0, "a_max": 2.0, "j_min": -10.0, "j_max": 12.0},
    "futures": [{"name": "only", "probability": 1.0}]})");
}

json Full() {
  json p = Minimal();
  p["weights"] = {{"v_ref", 2.0}, {"w_v", 3.0}, {"w_a", 4.0}, {"w_j", 5.0}, {"w_s", 6.0}};
  p["planner"] = "conservative";
  p["decision"] = {{"mode", "fixed"}, {"t_d", 0.7}};
  p["futures"] = json::parse(R"([
    {"name": "walks_on", "probability": 0.25, "obstacles": []},
    {"name": "crosses", "probability": 0.75, "obstacles": [
      {"agent": "ped", "t0": 1.0, "t1": 3.0, "s_lo": 4.0, "s_hi": 5.0},
      {"samples": [[0.0, 20.0, 20.6], [3.0, 24.5, 25.1]]}]}])");
  return p;
}

// The field an invalid document is rejected for.
std::string FieldOf(const json& doc) {
  std::string field = "(accepted)";
  try {
    ProblemFromJson(doc);
  } catch (const ProblemError& e) {
    field = e.field();
  }
  return field;
}

void ExpectWeights(const Weights& w, const Weights& expected) {
  EXPECT_EQ(w.v_ref, expected.v_ref);
  EXPECT_EQ(w.w_v, expected.w_v);
  EXPECT_EQ(w.w_a, expected.w_a);
  EXPECT_EQ(w.w_j, expected.w_j);
  EXPECT_EQ(w.w_s, expected.w_s);
}

TEST(ProblemJsonTest, EveryFieldLandsInItsPlace) {
  const PlanningProblem p = ProblemFromJson(Full());
  EXPECT_EQ(p.horizon.dt, 0.1);
  EXPECT_EQ(p.horizon.steps, 30);
  EXPECT_EQ(p.ego.s, 1.0);
  EXPECT_EQ(p.ego.v, 1.5);
  EXPECT_EQ(p.ego.a, -0.5);
  EXPECT_EQ(p.limits.v_max, 3.0);
  EXPECT_EQ(p.limits.a_min, -3.0);
  EXPECT_EQ(p.limits.a_max, 2.0);
  EXPECT_EQ(p.limits.j_min, -10.0);
  EXPECT_EQ(p.limits.j_max, 12.0);
  ExpectWeights(p.weights, {2.0, 3.0, 4.0, 5.0, 6.0});
  EXPECT_EQ(p.planner, PlannerKind::kConservative);
  EXPECT_EQ(p.decision.mode, DecisionConfig::Mode::kFixed);
  EXPECT_EQ(p.decision.t_d, 0.7);
  ASSERT_EQ(p.futures.size(), 2u);
  EXPECT_EQ(p.futures[0].name, "walks_on");
  EXPECT_EQ(p.futures[0].probability, 0.25);
  EXPECT_TRUE(p.futures[0].obstacles.empty());
  EXPECT_EQ(p.futures[1].name, "crosses");
  ASSERT_EQ(p.futures[1].obstacles.size(), 2u);
  // a rectangle is its two samples
  const StObstacle& rect = p.futures[1].obstacles[0];
  EXPECT_EQ(rect.agent, "ped");
  ASSERT_EQ(rect.samples.size(), 2u);
  EXPECT_EQ(rect.samples[0].t, 1.0);
  EXPECT_EQ(rect.samples[1].t, 3.0);
  EXPECT_EQ(rect.samples[0].s_lo, 4.0);
  EXPECT_EQ(rect.samples[1].s_hi, 5.0);
  const StObstacle& band = p.futures[1].obstacles[1];
  EXPECT_EQ(band.agent, "");  // agent is optional
  ASSERT_EQ(band.samples.size(), 2u);
  EXPECT_EQ(band.samples[1].t, 3.0);
  EXPECT_EQ(band.samples[1].s_lo, 24.5);
  EXPECT_EQ(band.samples[1].s_hi, 25.1);
}

TEST(ProblemJsonTest, OptionalFieldsTakeTheDocumentedDefaults) {
  const PlanningProblem p = ProblemFromJson(Minimal());
  ExpectWeights(p.weights, {3.0, 1.0, 1.0, 0.1, 0.1});  // README: v_ref, w_v, w_a, w_j, w_s
  EXPECT_EQ(p.planner, PlannerKind::kMulti);
  EXPECT_EQ(p.decision.mode, DecisionConfig::Mode::kSearch);
  EXPECT_TRUE(std::isinf(p.decision.reveal_time));  // the horizon
  EXPECT_TRUE(p.futures[0].obstacles.empty());

  // a weight given alone keeps the others' defaults
  json one = Minimal();
  one["weights"] = {{"w_s", 0.5}};
  Weights expected = DefaultWeights();
  expected.w_s = 0.5;
  ExpectWeights(ProblemFromJson(one).weights, expected);

  // search without reveal_time: the horizon; with it, that time
  json search = Minimal();
  search["decision"] = {{"mode", "search"}};
  EXPECT_TRUE(std::isinf(ProblemFromJson(search).decision.reveal_time));
  search["decision"]["reveal_time"] = 1.5;
  EXPECT_EQ(ProblemFromJson(search).decision.reveal_time, 1.5);
  for (const char* kind : {"multi", "most_likely", "conservative"}) {
    json k = Minimal();
    k["planner"] = kind;
    EXPECT_EQ(FieldOf(k), "(accepted)") << kind;
  }
}

TEST(ProblemJsonTest, StructuralErrorsNameTheFieldPath) {
  EXPECT_EQ(FieldOf(json::array()), "(document)");
  json p = Minimal();
  p["ego"] = 1.0;
  EXPECT_EQ(FieldOf(p), "ego");
  p = Minimal();
  p["ego"].erase("v");
  EXPECT_EQ(FieldOf(p), "ego.v");
  p = Minimal();
  p["limits"]["j_max"] = "10";
  EXPECT_EQ(FieldOf(p), "limits.j_max");
  p = Minimal();
  p["weights"] = json::array();
  EXPECT_EQ(FieldOf(p), "weights");
  p = Minimal();
  p["weights"] = {{"w_a", true}};
  EXPECT_EQ(FieldOf(p), "weights.w_a");
  p = Minimal();
  p["planner"] = 1;
  EXPECT_EQ(FieldOf(p), "planner");
  p = Minimal();
  p["futures"] = json::array();
  EXPECT_EQ(FieldOf(p), "futures");
  p = Minimal();
  p["futures"] = {1};
  EXPECT_EQ(FieldOf(p), "futures[0]");
  p = Minimal();
  p["futures"][0].erase("probability");
  EXPECT_EQ(FieldOf(p), "futures[0].probability");
  p = Minimal();
  p["futures"][0]["obstacles"] = json::object();
  EXPECT_EQ(FieldOf(p), "futures[0].obstacles");
}

TEST(ProblemJsonTest, DecisionErrorsNameTheFieldPath) {
  json p = Minimal();
  p["decision"] = "search";
  EXPECT_EQ(FieldOf(p), "decision");
  p["decision"] = json::object();
  EXPECT_EQ(FieldOf(p), "decision.mode");
  p["decision"] = {{"mode", 1}};
  EXPECT_EQ(FieldOf(p), "decision.mode");
  p["decision"] = {{"mode", "later"}};
  EXPECT_EQ(FieldOf(p), "decision.mode");
  p["decision"] = {{"mode", "fixed"}};  // fixed needs its step
  EXPECT_EQ(FieldOf(p), "decision.t_d");
  p["decision"] = {{"mode", "search"}, {"reveal_time", "soon"}};
  EXPECT_EQ(FieldOf(p), "decision.reveal_time");
}

TEST(ProblemJsonTest, ObstacleErrorsNameTheFieldPath) {
  const std::string at = "futures[1].obstacles[0]";
  auto with = [](const json& obstacle) {
    json p = Full();
    p["futures"][1]["obstacles"][0] = obstacle;
    return p;
  };
  EXPECT_EQ(FieldOf(with(1.0)), at);
  EXPECT_EQ(FieldOf(with(json::object())), at);                             // neither form
  EXPECT_EQ(FieldOf(with({{"t0", 0.0}, {"samples", json::array()}})), at);  // both forms
  EXPECT_EQ(FieldOf(with({{"t0", 0.0}, {"t1", 1.0}, {"s_lo", 0.0}})), at + ".s_hi");
  EXPECT_EQ(FieldOf(with({{"t0", 2.0}, {"t1", 1.0}, {"s_lo", 0.0}, {"s_hi", 1.0}})), at + ".t1");
  EXPECT_EQ(FieldOf(with({{"agent", 7}, {"samples", {{0.0, 1.0, 2.0}}}})), at + ".agent");
  EXPECT_EQ(FieldOf(with({{"samples", json::array()}})), at + ".samples");
  EXPECT_EQ(FieldOf(with({{"samples", {{0.0, 1.0}}}})), at + ".samples[0]");
  EXPECT_EQ(FieldOf(with({{"samples", {{0.0, 1.0, 2.0}, {1.0, "x", 2.0}}}})),
            at + ".samples[1][1]");
}

// ValidateProblem names a band sample's member ("samples[1].t"); the error names the
// document's field instead: the array element of a band, t0 / t1 of a rectangle.
TEST(ProblemJsonTest, ValidationErrorsAreMappedToTheDocumentsPath) {
  json p = Full();
  p["futures"][1]["obstacles"][1]["samples"][1][0] = -1.0;  // t before the first sample
  EXPECT_EQ(FieldOf(p), "futures[1].obstacles[1].samples[1][0]");
  p = Full();
  p["futures"][1]["obstacles"][1]["samples"][0][1] = 30.0;  // s_lo above s_hi
  EXPECT_EQ(FieldOf(p), "futures[1].obstacles[1].samples[0][1]");
  p = Full();
  p["futures"][1]["obstacles"][0]["t1"] = 2e12;
  EXPECT_EQ(FieldOf(p), "futures[1].obstacles[0].t1");
  p = Full();
  p["futures"][1]["obstacles"][0]["s_lo"] = 6.0;
  EXPECT_EQ(FieldOf(p), "futures[1].obstacles[0].s_lo");
  p = Full();
  p["limits"]["a_max"] = -1.0;
  EXPECT_EQ(FieldOf(p), "limits.a_max");
}

// The depth pre-scan counts brackets outside strings only, escaped quotes included.
TEST(ProblemJsonTest, TheDepthScanSkipsStrings) {
  const std::string deep(200, '[');
  EXPECT_NO_THROW(CheckProblemTextSize("{\"name\": \"" + deep + "\"}"));
  EXPECT_NO_THROW(CheckProblemTextSize("{\"name\": \"\\\"" + deep + "\"}"));
  EXPECT_THROW(CheckProblemTextSize("{\"name\": \"\\\\\"" + deep + "\"}"), ProblemError);
  json p = Minimal();
  p["futures"][0]["name"] = deep;
  EXPECT_EQ(ParseProblem(p.dump()).futures[0].name, deep);
}

// The field ParseProblem rejects a document's text for.
std::string FieldOfText(const std::string& text) {
  std::string field = "(accepted)";
  try {
    ParseProblem(text);
  } catch (const ProblemError& e) {
    field = e.field() + ": " + e.reason();
  }
  return field;
}

// Issue #18: plan's JSON as strict as the twin's YAML. nlohmann keeps the last of two equal
// keys silently ("dt": 0.1, "dt": 5 planned with 5).
TEST(ProblemJsonTest, AKeyGivenTwiceIsRefusedWithItsPath) {
  const std::string m = Minimal().dump();
  EXPECT_EQ(FieldOfText(m), "(accepted)");
  EXPECT_EQ(FieldOfText(R"({"dt": 0.1, "dt": 5})"), "dt: key given twice");
  std::string text = m;
  text.replace(text.find("\"ego\":{"), 7, R"("ego":{"v":1,)");
  EXPECT_EQ(FieldOfText(text), "ego.v: key given twice");
  text = m;
  text.replace(text.find("\"name\":\"only\""), 13, R"("name":"only","name":"x")");
  EXPECT_EQ(FieldOfText(text), "futures[0].name: key given twice");
  json p = Full();
  text = p.dump();
  // the second future's second obstacle: a band given its samples twice
  text.replace(text.find("{\"samples\""), 1, R"({"samples":[],)");
  EXPECT_EQ(FieldOfText(text), "futures[1].obstacles[1].samples: key given twice");
  // an empty key is named too (the fuzzer found a message with no field: {"":{"":0,"":1}})
  EXPECT_EQ(FieldOfText(R"({"":{"":0,"":1}})"), R"(""."": key given twice)");
  // and a key holding a control character is escaped: a message stays one line (fuzzer)
  text = m;
  text.replace(text.find("\"a_min\""), 7, R"("a_mi\n")");
  EXPECT_EQ(FieldOfText(text).find('\n'), std::string::npos) << FieldOfText(text);
  EXPECT_EQ(FieldOfText(text).rfind(R"(limits.a_mi\n: unknown key)", 0), 0U) << FieldOfText(text);
  // keys in different objects, and inside strings, are no repeat
  p = Minimal();
  p["futures"][0]["name"] = R"({"dt": 1, "dt": 2})";
  EXPECT_EQ(FieldOfText(p.dump()), "(accepted)");
}

TEST(ProblemJsonTest, UnknownKeysAreRefusedWithTheirPath) {
  // (the document, where the stray key goes): the error names that place
  const std::pair<json, const char*> cases[] = {
      {Minimal(), "/weigths"},
      {Minimal(), "/ego/x"},
      {Minimal(), "/limits/x"},
      {Full(), "/weights/w_q"},
      {Minimal(), "/futures/0/probabilty"},
      {Full(), "/futures/1/obstacles/0/samples_"},
      {Full(), "/futures/1/obstacles/1/t_0"},
      // a decision key of the other mode would be ignored: refused
      {Full(), "/decision/reveal_time"},
  };
  for (const auto& [doc, where] : cases) {
    json p = doc;
    p[json::json_pointer(where)] = 1.0;
    std::string field = std::string(where).substr(1);
    for (size_t at; (at = field.find('/')) != std::string::npos;) field[at] = '.';
    // json_pointer's "/futures/0" is "futures[0]" in the messages
    for (const char* i : {"0", "1"}) {
      const std::string from = std::string("futures.") + i, to = std::string("futures[") + i + "]";
      if (field.rfind(from, 0) == 0) field.replace(0, from.size(), to);
      const std::string obs = std::string(".obstacles.") + i;
      if (const size_t at = field.find(obs); at != std::string::npos) {
        field.replace(at, obs.size(), std::string(".obstacles[") + i + "]");
      }
    }
    EXPECT_EQ(FieldOf(p), field) << where;
  }
  json p = Minimal();
  p["decision"] = {{"mode", "search"}, {"t_d", 1.0}};
  EXPECT_EQ(FieldOf(p), "decision.t_d");
}

// The strict reading refuses nothing a shipped problem holds.
TEST(ProblemJsonTest, EveryShippedProblemStillParses) {
  int n = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(ddp::test::SourceDir() / "models/problems")) {
    if (e.path().extension() != ".json") continue;
    std::ifstream in(e.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(FieldOfText(text), "(accepted)") << e.path();
    ++n;
  }
  EXPECT_GE(n, 1);
}

TEST(ProblemJsonTest, TwoFuturesOfOneNameAreRefused) {
  json p = Full();
  p["futures"][1]["name"] = "walks_on";
  EXPECT_EQ(FieldOf(p), "futures[1].name");
  // one agent may block the path more than once in a future: its name repeats legitimately
  p = Full();
  p["futures"][1]["obstacles"][1]["agent"] = "ped";
  EXPECT_EQ(FieldOf(p), "(accepted)");
}

}  // namespace
}  // namespace ddp::planner
