#include "twin/sense/external_feed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/twin/crossing_scenario.h"
#include "tests/twin/mujoco_test_fixture.h"
#include "tests/twin/sense/udp_test_sender.h"
#include "twin/episode/episode.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {
namespace {

// The crossing scenario (its pedestrian really crossing) with an oncoming car in the other
// lane: two agents, one to feed by UDP and one to leave virtual.
std::string TwoAgents(const std::string& duration) {
  return testing::CrossingScenarioYaml("udp_mix", duration, "crosses") + R"(
  - name: car
    type: car
    size: [0.58, 0.31]
    futures:
      - name: drives_on
        path: [[12.0, 0.3], [-20.0, 0.3]]
        speed: 1.5
)";
}

class ExternalFeedTest : public testing::MujocoTest {
 protected:
  Scenario Parse(const std::string& text) { return ParseScenario(text, "test.yaml", Models()); }

  // The run with the feed's hooks: it amends the input and its staleness stops the run.
  static void Attach(ExternalFeed& feed, EpisodeOptions& opt) {
    opt.amend_input = [&feed](double now, planner::TickInput& in) { feed.Amend(now, in); };
    opt.stop = [&feed] { return feed.stale(); };
  }
};

// What a tracker sees of agent i at the world's time: its pose and its scripted velocity.
std::string TrackOf(const Scenario& sc, const World& world, int i, double t) {
  ExternalTrack k;
  k.id = sc.agents[i].name;
  k.stamp = t;
  const planner::Pose2 pose = world.AgentPose(i);
  const double v = sc.agents[i].Truth().Motion().SpeedAt(t);
  k.x = pose.x;
  k.y = pose.y;
  k.heading = pose.heading;
  k.vx = v * std::cos(pose.heading);
  k.vy = v * std::sin(pose.heading);
  return FormatExternalMessage(k);
}

std::string FixOf(const World& world, double t) {
  ExternalFix f;
  f.stamp = t;
  f.pose = world.Ego().pose;
  return FormatExternalMessage(f);
}

// The sender is paced by the run's own clock (on_tick, after each tick's physics, with the
// world's time as the stamp): on loopback a datagram is queued when sendto returns, so the
// next tick drains it whatever the machine's load, and the run stays lock-step.
TEST_F(ExternalFeedTest, ARealAndAVirtualAgentGiveTheAllVirtualRunsOutcome) {
  const Scenario sc = Parse(TwoAgents("8.0"));
  const RunMetrics virtual_run = RunEpisode(sc, Models(), EpisodeOptions{});

  ExternalFeed feed({"", "udp:127.0.0.1:0"}, {"ped", "car"});
  const testing::UdpTestSender sender(feed.agents_endpoint()->port);
  EpisodeOptions opt;
  Attach(feed, opt);
  int sent = 0;
  opt.on_tick = [&](const World& world, double t) {
    sender.Send(TrackOf(sc, world, 0, t) + "\n");
    ++sent;
  };
  const RunMetrics mixed = RunEpisode(sc, Models(), opt);

  EXPECT_FALSE(mixed.link_lost) << *mixed.link_lost;
  EXPECT_EQ(mixed.collided, virtual_run.collided);
  EXPECT_EQ(mixed.at_fault_collided, virtual_run.at_fault_collided);
  ASSERT_TRUE(virtual_run.reached_goal) << "the outcome compared is a whole drive";
  ASSERT_TRUE(mixed.reached_goal);
  // the tracks carry the scripted speed where the virtual sensor differences positions; the
  // test allows a centimetre of clearance and a tracking tick (measured: no difference)
  EXPECT_NEAR(mixed.min_clearance_m, virtual_run.min_clearance_m, 0.01);
  EXPECT_NEAR(*mixed.time_to_goal_s, *virtual_run.time_to_goal_s, 0.05);
  const InputCounters c = feed.Report().at("agents").counts;
  EXPECT_GT(sent, 200);
  // every datagram sent before the last tick's drain arrived and was taken
  EXPECT_GE(c.datagrams, static_cast<std::uint64_t>(sent - 1));
  EXPECT_EQ(c.accepted, c.datagrams);
  EXPECT_EQ(c.DroppedTotal(), 0u);
}

// Fixes of the true pose at every tick, stamped with its time: the stack gets what
// --perfect-localisation gives it, and the run is that run, bit for bit.
TEST_F(ExternalFeedTest, FixesFromOutsideReplaceTheTwinsLocalisation) {
  const Scenario sc = Parse(TwoAgents("3.0"));
  EpisodeOptions perfect;
  perfect.perfect_localisation = true;
  const RunMetrics reference = RunEpisode(sc, Models(), perfect);

  ExternalFeed feed({"udp:127.0.0.1:0", ""}, {"ped", "car"});
  const testing::UdpTestSender sender(feed.localisation_endpoint()->port);
  EpisodeOptions opt;
  Attach(feed, opt);
  opt.on_step = [&](const World& world, double t) {
    if (t == 0.0) sender.Send(FixOf(world, t));  // the first tick's, before any physics
  };
  opt.on_tick = [&](const World& world, double t) { sender.Send(FixOf(world, t)); };
  const RunMetrics outside = RunEpisode(sc, Models(), opt);
  const auto same = [](RunMetrics m) {
    nlohmann::json j = ToJson(m);
    for (const char* wall : {"plan_ms", "wall_time_s", "estimate"}) j.erase(wall);
    return j;
  };
  EXPECT_EQ(same(outside), same(reference));
  EXPECT_NE(same(RunEpisode(sc, Models(), EpisodeOptions{})), same(reference))
      << "the twin's own localisation (noisy, late) gives another run";
  EXPECT_EQ(feed.Report().at("localisation").counts.DroppedTotal(), 0u);
}

TEST_F(ExternalFeedTest, StaleLocalisationStopsTheCarWithinItsAge) {
  const Scenario sc = Parse(TwoAgents("8.0"));
  ExternalFeed feed({"udp:127.0.0.1:0", ""}, {"ped", "car"});
  const testing::UdpTestSender sender(feed.localisation_endpoint()->port);
  EpisodeOptions opt;
  Attach(feed, opt);
  constexpr double kLast = 1.0;  // the localiser's last fix
  opt.on_tick = [&](const World& world, double t) {
    if (t <= kLast + 1e-9) sender.Send(FixOf(world, t));
  };
  const RunMetrics m = RunEpisode(sc, Models(), opt);
  ASSERT_TRUE(m.link_lost);
  EXPECT_NE(m.link_lost->find("localisation udp:127.0.0.1:"), std::string::npos) << *m.link_lost;
  EXPECT_NE(m.link_lost->find("(stale after 0.50 s)"), std::string::npos) << *m.link_lost;
  // stale once older than the age (checked at a tick), stopped at the next tick
  EXPECT_GT(m.sim_time_s, kLast + kLocalisationStaleS);
  EXPECT_LE(m.sim_time_s, kLast + kLocalisationStaleS + 0.04 + 1e-9);
  EXPECT_EQ(feed.Report().at("localisation").counts.DroppedTotal(), 0u);
}

TEST_F(ExternalFeedTest, StaleTracksStopTheCarWithinTheirAge) {
  const Scenario sc = Parse(TwoAgents("8.0"));
  ExternalFeed feed({"", "udp:127.0.0.1:0"}, {"ped", "car"});
  const testing::UdpTestSender sender(feed.agents_endpoint()->port);
  EpisodeOptions opt;
  Attach(feed, opt);
  constexpr double kLast = 1.0;
  opt.on_tick = [&](const World& world, double t) {
    if (t <= kLast + 1e-9) sender.Send(TrackOf(sc, world, 1, t));
  };
  const RunMetrics m = RunEpisode(sc, Models(), opt);
  ASSERT_TRUE(m.link_lost);
  EXPECT_NE(m.link_lost->find("no track of car for"), std::string::npos) << *m.link_lost;
  EXPECT_GT(m.sim_time_s, kLast + kTracksStaleS);
  EXPECT_LE(m.sim_time_s, kLast + kTracksStaleS + 0.04 + 1e-9);
}

TEST_F(ExternalFeedTest, BadDatagramsOnTheSocketAreCountedAndTheRunGoesOn) {
  const Scenario sc = Parse(TwoAgents("1.0"));
  ExternalFeed feed({"", "udp:127.0.0.1:0"}, {"ped", "car"});
  const testing::UdpTestSender sender(feed.agents_endpoint()->port);
  EpisodeOptions opt;
  Attach(feed, opt);
  opt.on_tick = [&](const World& world, double t) {
    sender.Send(TrackOf(sc, world, 0, t));
    sender.Send("not json");
    sender.Send(std::string(kMaxDatagramBytes + 1, '{'));
    sender.Send(TrackOf(sc, world, 0, t));  // the same stamp again
  };
  const RunMetrics m = RunEpisode(sc, Models(), opt);
  EXPECT_FALSE(m.link_lost);
  const InputCounters c = feed.Report().at("agents").counts;
  EXPECT_GT(c.accepted, 40u);
  EXPECT_EQ(c.Dropped(DropReason::kMalformed), c.accepted);
  EXPECT_EQ(c.Dropped(DropReason::kOversized), c.accepted);
  EXPECT_EQ(c.Dropped(DropReason::kOutOfOrder), c.accepted);
}

}  // namespace
}  // namespace ddp::twin
