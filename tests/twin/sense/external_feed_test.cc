#include "twin/sense/external_feed.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <utility>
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

// What one run with an outside input sent and what became of it.
struct FedRun {
  RunMetrics metrics;
  InputCounters counts;  // of the one input
  int sent = 0;          // datagrams
};

// What a sender sends at a time: datagrams for the world as it is then.
using Sender = std::function<std::vector<std::string>(const World& world, double t)>;

class ExternalFeedTest : public testing::MujocoTest {
 protected:
  Scenario Parse(const std::string& text) { return ParseScenario(text, "test.yaml", Models()); }

  // Runs sc with one outside input (--localisation, else --agents) on a free loopback port,
  // its hooks attached (it amends the input; its staleness stops the run). The sender is paced
  // by the run's own clock: at t = 0 and after every tick's physics, with the world's time as
  // the stamp. On loopback a datagram is queued when sendto returns, so the next tick drains
  // it whatever the machine's load, and the run stays lock-step.
  FedRun RunFed(const Scenario& sc, bool localisation, const Sender& send,
                EpisodeOptions opt = {}) {
    ExternalFeed feed(localisation ? ExternalFeedOptions{"udp:127.0.0.1:0", ""}
                                   : ExternalFeedOptions{"", "udp:127.0.0.1:0"},
                      {"ped", "car"});
    const testing::UdpTestSender sender(
        (localisation ? feed.localisation_endpoint() : feed.agents_endpoint())->port);
    opt.amend_input = [&feed](double now, planner::TickInput& in) { feed.Amend(now, in); };
    opt.stop = [&feed] { return feed.stale(); };
    FedRun run;
    const auto send_now = [&](const World& world, double t) {
      for (const std::string& d : send(world, t)) {
        sender.Send(d);
        ++run.sent;
      }
    };
    opt.on_step = [&](const World& world, double t) {
      if (t == 0.0) send_now(world, t);  // the first tick's, before any physics
    };
    opt.on_tick = send_now;
    run.metrics = RunEpisode(sc, Models(), opt);
    run.counts = feed.Report().begin()->second.counts;
    return run;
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

TEST_F(ExternalFeedTest, ARealAndAVirtualAgentGiveTheAllVirtualRunsOutcome) {
  const Scenario sc = Parse(TwoAgents("8.0"));
  const RunMetrics virtual_run = RunEpisode(sc, Models(), EpisodeOptions{});
  const FedRun run = RunFed(sc, false, [&](const World& world, double t) {
    return std::vector<std::string>{TrackOf(sc, world, 0, t) + "\n"};
  });
  const RunMetrics& mixed = run.metrics;

  EXPECT_FALSE(mixed.link_lost) << *mixed.link_lost;
  EXPECT_EQ(mixed.collided, virtual_run.collided);
  EXPECT_EQ(mixed.at_fault_collided, virtual_run.at_fault_collided);
  ASSERT_TRUE(virtual_run.reached_goal) << "the outcome compared is a whole drive";
  ASSERT_TRUE(mixed.reached_goal);
  // the tracks carry the scripted speed where the virtual sensor differences positions; the
  // test allows a centimetre of clearance and a tracking tick (measured: no difference)
  EXPECT_NEAR(mixed.min_clearance_m, virtual_run.min_clearance_m, 0.01);
  EXPECT_NEAR(*mixed.time_to_goal_s, *virtual_run.time_to_goal_s, 0.05);
  EXPECT_GT(run.sent, 200);
  // every datagram sent before the last tick's drain arrived and was taken
  EXPECT_GE(run.counts.datagrams, static_cast<std::uint64_t>(run.sent - 1));
  EXPECT_EQ(run.counts.accepted, run.counts.datagrams);
  EXPECT_EQ(run.counts.DroppedTotal(), 0u);
}

// Fixes of the true pose at every tick, stamped with its time: the stack gets what
// --perfect-localisation gives it, and the run is that run, bit for bit.
TEST_F(ExternalFeedTest, FixesFromOutsideReplaceTheTwinsLocalisation) {
  const Scenario sc = Parse(TwoAgents("3.0"));
  EpisodeOptions perfect;
  perfect.perfect_localisation = true;
  const RunMetrics reference = RunEpisode(sc, Models(), perfect);
  const FedRun outside = RunFed(sc, true, [](const World& world, double t) {
    return std::vector<std::string>{FixOf(world, t)};
  });
  const auto same = [](const RunMetrics& m) {
    nlohmann::json j = ToJson(m);
    for (const char* wall : {"plan_ms", "wall_time_s", "estimate"}) j.erase(wall);
    return j;
  };
  EXPECT_EQ(same(outside.metrics), same(reference));
  EXPECT_NE(same(RunEpisode(sc, Models(), EpisodeOptions{})), same(reference))
      << "the twin's own localisation (noisy, late) gives another run";
  EXPECT_EQ(outside.counts.DroppedTotal(), 0u);
}

// An input that sends until t = 1 s and then falls silent stops the car once its last message
// is older than `age`: checked at every tick, stopped at the next.
void ExpectStoppedWithin(const FedRun& run, double age, const std::string& mention) {
  constexpr double kLast = 1.0;
  const RunMetrics& m = run.metrics;
  ASSERT_TRUE(m.link_lost);
  EXPECT_NE(m.link_lost->find(mention), std::string::npos) << *m.link_lost;
  EXPECT_GT(m.sim_time_s, kLast + age);
  EXPECT_LE(m.sim_time_s, kLast + age + 0.04 + 1e-9);
  EXPECT_EQ(run.counts.DroppedTotal(), 0u);
}

// Sends `message` at every tick up to t = 1 s, nothing after.
Sender UntilOneSecond(std::function<std::string(const World&, double)> message) {
  return [message = std::move(message)](const World& world, double t) {
    return t <= 1.0 + 1e-9 ? std::vector<std::string>{message(world, t)}
                           : std::vector<std::string>{};
  };
}

TEST_F(ExternalFeedTest, StaleLocalisationStopsTheCarWithinItsAge) {
  const FedRun run = RunFed(Parse(TwoAgents("8.0")), true, UntilOneSecond(FixOf));
  ExpectStoppedWithin(run, ExternalInputsSpec{}.localisation_stale_s,
                      "localisation udp:127.0.0.1:");
  EXPECT_NE(run.metrics.link_lost.value_or("").find("(stale after 0.50 s)"), std::string::npos);
}

TEST_F(ExternalFeedTest, StaleTracksStopTheCarWithinTheirAge) {
  const Scenario sc = Parse(TwoAgents("8.0"));
  const FedRun run = RunFed(sc, false, UntilOneSecond([&sc](const World& world, double t) {
                              return TrackOf(sc, world, 1, t);
                            }));
  ExpectStoppedWithin(run, ExternalInputsSpec{}.tracks_stale_s, "no track of car for");
}

TEST_F(ExternalFeedTest, BadDatagramsOnTheSocketAreCountedAndTheRunGoesOn) {
  const Scenario sc = Parse(TwoAgents("1.0"));
  const FedRun run = RunFed(sc, false, [&sc](const World& world, double t) {
    return std::vector<std::string>{TrackOf(sc, world, 0, t), "not json",
                                    std::string(kMaxDatagramBytes + 1, '{'),
                                    TrackOf(sc, world, 0, t)};  // the same stamp again
  });
  EXPECT_FALSE(run.metrics.link_lost);
  const InputCounters& c = run.counts;
  EXPECT_GT(c.accepted, 40u);
  EXPECT_EQ(c.Dropped(DropReason::kMalformed), c.accepted);
  EXPECT_EQ(c.Dropped(DropReason::kOversized), c.accepted);
  EXPECT_EQ(c.Dropped(DropReason::kOutOfOrder), c.accepted);
}

}  // namespace
}  // namespace ddp::twin
