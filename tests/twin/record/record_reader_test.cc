// Reading a record back (twin/record/record_reader.h): ticks with their commands, the truth
// poses; a cut last line (a killed run) is dropped and reported; any other line that does not
// read is an error naming the file, the line number and the field.

#include "twin/record/record_reader.h"

#include <gtest/gtest.h>

#include <string>

#include "planner/core/input_error.h"

namespace ddp::twin {
namespace {

// a header line for one agent, "ped"
std::string Header() {
  RecordHeader h;
  h.scenario_file = "x.yaml";
  h.agents = {"ped"};
  return ToJson(h).dump() + "\n";
}

const std::string kTruth =
    R"({"e":"truth","t":0.0,"ego":{"x":-10.0,"y":-0.3,"heading":0.0,"speed":2.5,"steering":0.0},)"
    R"("agents":[{"x":7.0,"y":-0.85,"heading":3.14}]})"
    "\n";
const std::string kInput0 =
    R"({"e":"input","t":0.0,"tick":0,"localisation":null,"odometry":null,)"
    R"("observations":[{"t":0.0,"x":7.0,"y":-0.85,"speed":0.0,"heading":null}]})"
    "\n";
const std::string kCommand0 = R"({"e":"command","t":0.0,"tick":0,"speed":2.5,"steering":0.01})"
                              "\n";
const std::string kInput1 =
    R"({"e":"input","t":0.02,"tick":1,"localisation":null,"odometry":null,"observations":[]})"
    "\n";
const std::string kFrame = R"({"e":"frame","t":0.0,"dir":"out","hex":"020104408403"})"
                           "\n";

// the message of the InputError that parsing `text` throws ("" if none)
std::string ErrorOf(const std::string& text) {
  try {
    ParseRecord(text, "r.rec");
  } catch (const planner::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RecordReader, ReadsTicksCommandsTruthAndFrames) {
  const Record r = ParseRecord(Header() + kFrame + kTruth + kInput0 + kCommand0 + kInput1 +
                                   R"({"e":"end","t":0.02,"ticks":2,"link_lost":null})" + "\n",
                               "r.rec");
  EXPECT_EQ(r.header.agents, std::vector<std::string>{"ped"});
  ASSERT_EQ(r.ticks.size(), 2U);
  EXPECT_EQ(r.ticks[0].line, 4);
  ASSERT_TRUE(r.ticks[0].command);
  EXPECT_EQ(r.ticks[0].command->steering, 0.01);
  EXPECT_EQ(r.ticks[0].command_line, 5);
  ASSERT_EQ(r.ticks[0].input.observations.size(), 1U);
  EXPECT_EQ(r.ticks[0].input.observations[0]->x, 7.0);
  EXPECT_FALSE(r.ticks[1].command);
  EXPECT_EQ(r.ticks[1].input.now, 0.02);
  ASSERT_EQ(r.truth.size(), 1U);
  EXPECT_EQ(r.truth[0].ego.x, -10.0);
  EXPECT_EQ(r.truth[0].agents[0].heading, 3.14);
  EXPECT_EQ(r.frames_out, 1);
  EXPECT_TRUE(r.ended);
  EXPECT_EQ(r.cut_bytes, 0);
  EXPECT_EQ(r.lines, 7);
}

TEST(RecordReader, ACutLastLineIsDroppedAndReported) {
  const std::string cut = kCommand0.substr(0, 20);  // a killed run: no newline
  const Record r = ParseRecord(Header() + kTruth + kInput0 + cut, "r.rec");
  ASSERT_EQ(r.ticks.size(), 1U);
  EXPECT_FALSE(r.ticks[0].command);
  EXPECT_EQ(r.cut_bytes, 20);
  EXPECT_FALSE(r.ended);
  EXPECT_EQ(r.lines, 3);
  // even a last line that would parse: without its newline it was not written whole
  EXPECT_EQ(ParseRecord(Header() + kTruth + kInput0 + R"({"e":"end","t":1})", "r").cut_bytes, 17);
}

TEST(RecordReader, ACorruptMiddleLineIsAnErrorWithItsNumber) {
  EXPECT_EQ(ErrorOf(Header() + kTruth + "{\"e\":\"inp\n" + kInput0),
            "r.rec: line 3: not a JSON line");
  EXPECT_EQ(ErrorOf(Header() + kTruth + "[1,2]\n"), "r.rec: line 3: expected a JSON object");
  EXPECT_EQ(ErrorOf(Header() +
                    R"({"e":"input","t":0.0,"tick":0,"localisation":null,)"
                    R"("odometry":{"speed":1},"observations":[]})" +
                    "\n"),
            "r.rec: line 2: odometry: stamp: missing");
  EXPECT_EQ(ErrorOf(Header() + R"({"t":0.0})" + "\n"),
            "r.rec: line 2: e: expected the event's kind");
}

TEST(RecordReader, TicksMustComeInOrderWithTheirCommandsAfterThem) {
  EXPECT_EQ(ErrorOf(Header() + kInput1), "r.rec: line 2: tick: 1 where tick 0 comes next");
  EXPECT_EQ(ErrorOf(Header() + kCommand0),
            "r.rec: line 2: tick: a command for tick 0 without its input line before it");
  EXPECT_EQ(ErrorOf(Header() + kInput0 + kCommand0 + kCommand0),
            "r.rec: line 4: tick: a command for tick 0 without its input line before it");
  EXPECT_EQ(ErrorOf(Header() + R"({"e":"end","t":0.0})" + "\n" + kInput0),
            "r.rec: line 3: a line after the record's end line");
  EXPECT_EQ(ErrorOf(Header() + Header()), "r.rec: line 2: a second header");
}

TEST(RecordReader, ObservationsAndTruthMustMatchTheHeadersAgents) {
  EXPECT_NE(ErrorOf(Header() +
                    R"({"e":"input","t":0.0,"tick":0,"localisation":null,)"
                    R"("odometry":null,"observations":[null,null]})" +
                    "\n")
                .find("line 2: observations: 2 for the header's 1 agents"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Header() +
                    R"({"e":"truth","t":0.0,"ego":{"x":0,"y":0,"heading":0,)"
                    R"("speed":0,"steering":0},"agents":[]})" +
                    "\n")
                .find("line 2: agents: 0 poses"),
            std::string::npos);
}

TEST(RecordReader, NotARecordAtAll) {
  EXPECT_EQ(ErrorOf(""), "r.rec: empty: not a ddplan record");
  EXPECT_EQ(ErrorOf("{\"format\":\"ddplan-reco"),
            "r.rec: its header line is cut: nothing to replay");
  EXPECT_NE(ErrorOf("{\"a\":1}\n").find("r.rec: line 1: format: not a ddplan record"),
            std::string::npos);
  EXPECT_THROW(ReadRecord("/nonexistent/r.rec"), planner::InputError);
}

TEST(RecordReader, KindsItDoesNotKnowAreSkipped) {
  const Record r =
      ParseRecord(Header() + R"({"e":"later_addition","t":0.5,"x":1})" + "\n" + kInput0, "r.rec");
  EXPECT_EQ(r.ticks.size(), 1U);
}

}  // namespace
}  // namespace ddp::twin
