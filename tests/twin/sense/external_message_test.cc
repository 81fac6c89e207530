#include "twin/sense/external_message.h"

#include <gtest/gtest.h>

#include <string>
#include <variant>

namespace ddp::twin {
namespace {

// The error a line gets: its reason and message.
ExternalMessageError ErrorOf(const std::string& line) {
  try {
    (void)ParseExternalMessage(line);
  } catch (const ExternalMessageError& e) {
    return e;
  }
  ADD_FAILURE() << "parsed: " << line;
  return ExternalMessageError(DropReason::kMalformed, "");
}

void ExpectError(const std::string& line, DropReason reason, const std::string& mention) {
  const ExternalMessageError e = ErrorOf(line);
  EXPECT_EQ(e.reason(), reason) << line << ": " << e.what();
  EXPECT_NE(std::string(e.what()).find(mention), std::string::npos)
      << line << " → " << e.what() << " should name " << mention;
}

TEST(ExternalMessageTest, AFixAndATrackParseWithTheirOptionalFields) {
  const ExternalMessage f = ParseExternalMessage(
      R"({"v":1,"type":"fix","stamp":2.5,"x":3,"y":-0.3,"yaw":0.1,"speed":1.5,)"
      R"("cov":[0.01,0,0, 0,0.01,0, 0,0,0.001]})");
  const auto& fix = std::get<ExternalFix>(f);
  EXPECT_EQ(fix.stamp, 2.5);
  EXPECT_EQ(fix.pose.x, 3.0);
  EXPECT_EQ(fix.pose.y, -0.3);
  EXPECT_EQ(fix.pose.heading, 0.1);
  EXPECT_EQ(fix.speed, 1.5);
  ASSERT_TRUE(fix.covariance);
  EXPECT_EQ((*fix.covariance)[8], 0.001);

  const ExternalMessage t = ParseExternalMessage(
      R"({"v":1,"type":"track","id":"ped","stamp":1,"x":5,"y":0.75,"heading":-1.5,"vx":0,"vy":-1})");
  const auto& track = std::get<ExternalTrack>(t);
  EXPECT_EQ(track.id, "ped");
  EXPECT_EQ(track.vy, -1.0);
  EXPECT_FALSE(track.covariance);
  EXPECT_FALSE(std::get<ExternalFix>(
                   ParseExternalMessage(R"({"v":1,"type":"fix","stamp":0,"x":0,"y":0,"yaw":0})"))
                   .speed);
}

TEST(ExternalMessageTest, FormatReadsBackBitForBit) {
  ExternalTrack t;
  t.id = "car \"2\"";
  t.stamp = 0.1 + 0.2;
  t.x = 1.0 / 3.0;
  t.y = -1e-300;
  t.heading = 3.141592653589793;
  t.vx = 2.0 / 7.0;
  t.vy = -0.0;
  t.covariance = std::array<double, 16>{};
  (*t.covariance)[5] = 0.25;
  EXPECT_EQ(std::get<ExternalTrack>(ParseExternalMessage(FormatExternalMessage(t))), t);
  ExternalFix f;
  f.stamp = 12.345678901234567;
  f.pose = {1e-17, 123456.789, -2.0};
  f.speed = 0.7;
  EXPECT_EQ(std::get<ExternalFix>(ParseExternalMessage(FormatExternalMessage(f))), f);
}

TEST(ExternalMessageTest, BadMessagesNameTheirField) {
  const DropReason bad = DropReason::kMalformed;
  ExpectError("{", bad, "not a JSON value");
  ExpectError("[1]", bad, "must be a JSON object");
  ExpectError(R"({"type":"fix"})", bad, "v: missing");
  ExpectError(R"({"v":2,"type":"fix"})", bad, "version 2");
  ExpectError(R"({"v":1.0,"type":"fix"})", bad, "v: must be 1");
  ExpectError(R"({"v":1,"type":"pose"})", bad, "type: must be");
  ExpectError(R"({"v":1})", bad, "type: missing");
  ExpectError(R"({"v":1,"type":"fix","stamp":1,"x":0,"y":0})", bad, "fix.yaw: missing");
  ExpectError(R"({"v":1,"type":"fix","stamp":"1","x":0,"y":0,"yaw":0})", bad,
              "fix.stamp: must be a number");
  ExpectError(R"({"v":1,"type":"fix","stamp":1,"x":0,"y":0,"yaw":0,"z":0})", bad,
              "fix.z: not a field");
  ExpectError(R"({"v":1,"type":"fix","stamp":1,"x":0,"y":0,"yaw":0,"cov":[1,2]})", bad,
              "fix.cov: must be an array of 9");
  ExpectError(R"({"v":1,"type":"fix","stamp":1,"x":0,"y":0,"yaw":0,"cov":[1,2,0,0,1,0,0,0,1]})",
              bad, "fix.cov: must be symmetric");
  ExpectError(R"({"v":1,"type":"fix","stamp":1,"x":0,"y":0,"yaw":0,"cov":[-1,0,0,0,1,0,0,0,1]})",
              bad, "variance");
  ExpectError(R"({"v":1,"type":"track","stamp":1,"x":0,"y":0,"heading":0,"vx":0,"vy":0})", bad,
              "track.id: missing");
  ExpectError(R"({"v":1,"type":"track","id":"","stamp":1,"x":0,"y":0,"heading":0,"vx":0,"vy":0})",
              bad, "track.id: must be a non-empty string");
  ExpectError(R"({"v":1,"type":"track","id":"a","stamp":1,"x":0,"y":0,"heading":0,"vx":0})", bad,
              "track.vy: missing");
}

TEST(ExternalMessageTest, NonFiniteAndOversizedHaveTheirOwnReasons) {
  ExpectError(R"({"v":1,"type":"fix","stamp":1,"x":1e999,"y":0,"yaw":0})", DropReason::kNonFinite,
              "a number is not finite");
  ExpectError(R"({"v":1,"type":"track","id":"a","stamp":1,"x":0,"y":0,"heading":0,"vx":0,)"
              R"("vy":0,"cov":[0,0,0,0,0,0,0,0,0,0,-1e400,0,0,0,0,0]})",
              DropReason::kNonFinite, "a number is not finite");
  ExpectError(std::string(kMaxDatagramBytes + 1, ' '), DropReason::kOversized, "longer than");
}

TEST(ExternalMessageTest, ADatagramsLinesAreItsNonBlankLines) {
  const auto lines = DatagramLines("a\r\n\n  \nb\nc");
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "a");
  EXPECT_EQ(lines[1], "b");
  EXPECT_EQ(lines[2], "c");
  EXPECT_TRUE(DatagramLines("").empty());
  EXPECT_TRUE(DatagramLines("\n\n").empty());
}

}  // namespace
}  // namespace ddp::twin
