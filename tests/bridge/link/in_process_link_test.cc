#include "tests/bridge/link/in_process_link.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ddp::bridge {
namespace {

TEST(InProcessLinkTest, WorldSeesTheLatestTargetsAndTheirCount) {
  InProcessLink link;
  EXPECT_FALSE(link.LatestTargets().has_value());
  EXPECT_EQ(link.targets_sequence(), 0u);
  link.SendTargets({1000.0, 0.4});
  link.SendTargets({2000.0, 0.6});
  ASSERT_TRUE(link.LatestTargets().has_value());
  EXPECT_EQ(link.LatestTargets()->erpm, 2000.0);
  EXPECT_EQ(link.LatestTargets()->servo, 0.6);
  EXPECT_EQ(link.targets_sequence(), 2u);
}

TEST(InProcessLinkTest, TelemetryArrivesFirstInFirstOut) {
  InProcessLink link;
  EXPECT_FALSE(link.PollTelemetry().has_value());
  link.PublishTelemetry({.stamp = 0.1, .erpm = 10.0});
  link.PublishTelemetry({.stamp = 0.2, .erpm = 20.0});
  EXPECT_EQ(link.pending_telemetry(), 2u);
  EXPECT_EQ(link.PollTelemetry()->erpm, 10.0);
  EXPECT_EQ(link.PollTelemetry()->erpm, 20.0);
  EXPECT_FALSE(link.PollTelemetry().has_value());
}

TEST(InProcessLinkTest, FullQueueDropsTheOldestSample) {
  InProcessLink link(2);
  for (int i = 1; i <= 5; ++i) link.PublishTelemetry({.stamp = 0.1 * i, .tachometer = i});
  EXPECT_EQ(link.dropped_telemetry(), 3u);
  EXPECT_EQ(link.PollTelemetry()->tachometer, 4);
  EXPECT_EQ(link.PollTelemetry()->tachometer, 5);
  EXPECT_THROW(InProcessLink(0), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::bridge
