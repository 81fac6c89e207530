// The record's line values (twin/record/record_format.h): every number reads back as the same
// bits, non-finite ones included; a header that is not a version-1 ddplan record, or a field
// of the wrong type, is an error naming the line and the field.

#include "twin/record/record_format.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "planner/core/input_error.h"

namespace ddp::twin {
namespace {

using nlohmann::json;

std::uint64_t Bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// through text, as a record is written and read
json ThroughText(const json& j) { return json::parse(j.dump()); }

TEST(RecordFormat, TickInputReadsBackBitForBit) {
  planner::TickInput in;
  in.now = 0.1 + 0.2;  // 0.30000000000000004: needs all 17 digits
  in.localisation = planner::LocalisationFix{1.0 / 3.0, {-0.0, 1e-300, std::nextafter(3.0, 4.0)}};
  in.odometry = bridge::Odometry{0.14000000000000001, 2.509536194191591, 0.036, 5e-324, -7.0,
                                 1.0 / 7.0,           -3.141592653589793};
  in.observations = {std::nullopt,
                     planner::AgentObservation(0.3, 6.992263364767579, -0.85, 0.0, -3.1278561),
                     planner::AgentObservation(0.3, 1.0, 2.0, 0.5)};  // no heading
  json line = ToJson(in);
  line["t"] = RecordNumber(in.now);
  const planner::TickInput back = TickInputFromJson(ThroughText(line), "r: line 2");
  EXPECT_EQ(Bits(back.now), Bits(in.now));
  ASSERT_TRUE(back.localisation);
  EXPECT_EQ(Bits(back.localisation->stamp), Bits(in.localisation->stamp));
  EXPECT_EQ(Bits(back.localisation->pose.x), Bits(-0.0));  // the sign of zero kept
  EXPECT_EQ(Bits(back.localisation->pose.y), Bits(1e-300));
  EXPECT_EQ(Bits(back.localisation->pose.heading), Bits(in.localisation->pose.heading));
  ASSERT_TRUE(back.odometry);
  EXPECT_EQ(Bits(back.odometry->yaw_rate), Bits(5e-324));  // a subnormal
  EXPECT_EQ(Bits(back.odometry->y), Bits(1.0 / 7.0));
  EXPECT_EQ(Bits(back.odometry->yaw), Bits(in.odometry->yaw));
  ASSERT_EQ(back.observations.size(), 3U);
  EXPECT_FALSE(back.observations[0]);
  ASSERT_TRUE(back.observations[1] && back.observations[1]->heading);
  EXPECT_EQ(Bits(*back.observations[1]->heading), Bits(-3.1278561));
  ASSERT_TRUE(back.observations[2]);
  EXPECT_FALSE(back.observations[2]->heading);
}

TEST(RecordFormat, NonFiniteNumbersAreWrittenAsNamesAndReadBack) {
  const double inf = std::numeric_limits<double>::infinity();
  const json j = {
      {"a", RecordNumber(inf)}, {"b", RecordNumber(-inf)}, {"c", RecordNumber(std::nan(""))}};
  EXPECT_EQ(j.dump(), R"({"a":"Infinity","b":"-Infinity","c":"NaN"})");
  const json back = ThroughText(j);
  EXPECT_EQ(ReadNumber(back, "a", "w"), inf);
  EXPECT_EQ(ReadNumber(back, "b", "w"), -inf);
  EXPECT_TRUE(std::isnan(ReadNumber(back, "c", "w")));
}

TEST(RecordFormat, ABadNumberNamesTheLineAndTheField) {
  const json j = {{"speed", "fast"}};
  try {
    ReadNumber(j, "speed", "r.rec: line 7");
    FAIL() << "no error";
  } catch (const planner::InputError& e) {
    EXPECT_STREQ(e.what(), "r.rec: line 7: speed: expected a number");
  }
  EXPECT_THROW(ReadNumber(j, "steering", "w"), planner::InputError);  // missing
  EXPECT_THROW(CommandFromJson(json::parse(R"({"speed":1.0})"), "w"), planner::InputError);
}

RecordHeader SomeHeader() {
  RecordHeader h;
  h.scenario_file = "models/scenarios/x.yaml";
  h.scenario_text = "name: x\n";
  h.car_text = "calibration: {}\n";
  h.margin = 0.25;
  h.truths = {{"ped", "crosses"}};
  h.planner = "conservative";
  h.solver = "osqp";
  h.seed = 18446744073709551615ULL;  // the largest seed survives (no double in between)
  h.rates.plan_rate_hz = 20.0;
  h.bridge = "pty";
  h.vesc_firmware = "6.05";
  h.vesc_latency = 0.08;
  h.perfect_localisation = true;
  h.agents = {"ped"};
  return h;
}

TEST(RecordFormat, HeaderReadsBackAndStartsWithFormatAndVersion) {
  const RecordHeader h = SomeHeader();
  const std::string text = ToJson(h).dump();
  EXPECT_EQ(text.rfind(R"({"format":"ddplan-record","version":1,)", 0), 0U) << text;
  const RecordHeader back = HeaderFromJson(json::parse(text), "r: line 1");
  EXPECT_EQ(back.scenario_file, h.scenario_file);
  EXPECT_EQ(back.scenario_text, h.scenario_text);
  EXPECT_EQ(back.car_text, h.car_text);
  EXPECT_EQ(back.margin, h.margin);
  EXPECT_EQ(back.truths, h.truths);
  EXPECT_EQ(back.planner, h.planner);
  EXPECT_EQ(back.solver, h.solver);
  EXPECT_EQ(back.seed, h.seed);
  EXPECT_EQ(back.rates.plan_rate_hz, 20.0);
  EXPECT_EQ(back.bridge, "pty");
  EXPECT_EQ(back.vesc_firmware, "6.05");
  EXPECT_EQ(back.vesc_latency, 0.08);
  EXPECT_TRUE(back.perfect_localisation);
  EXPECT_FALSE(back.realtime);
  EXPECT_EQ(back.agents, h.agents);
}

TEST(RecordFormat, AHeaderOfAnotherFormatOrVersionIsRefused) {
  json j = json::parse(ToJson(SomeHeader()).dump());
  j["version"] = 2;
  try {
    HeaderFromJson(j, "r.rec: line 1");
    FAIL() << "no error";
  } catch (const planner::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("r.rec: line 1: version: 2 is not supported"),
              std::string::npos)
        << e.what();
  }
  j["version"] = 1;
  j["format"] = "something-else";
  EXPECT_THROW(HeaderFromJson(j, "w"), planner::InputError);
  j["format"] = "ddplan-record";
  j["seed"] = -1;
  EXPECT_THROW(HeaderFromJson(j, "w"), planner::InputError);
  j.erase("seed");
  EXPECT_THROW(HeaderFromJson(j, "w"), planner::InputError);
}

TEST(RecordFormat, HexIsTwoLowerCaseDigitsPerByte) {
  const std::vector<std::uint8_t> bytes = {0x02, 0x01, 0x04, 0xAB, 0xFF, 0x00};
  EXPECT_EQ(Hex(bytes), "020104abff00");
  EXPECT_EQ(Hex({}), "");
}

}  // namespace
}  // namespace ddp::twin
