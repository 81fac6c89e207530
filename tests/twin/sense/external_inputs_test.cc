#include "twin/sense/external_inputs.h"

#include <gtest/gtest.h>

#include <string>

namespace ddp::twin {
namespace {

std::string Fix(double stamp, double x = 1.0) {
  ExternalFix f;
  f.stamp = stamp;
  f.pose = {x, -0.3, 0.0};
  return FormatExternalMessage(f);
}

std::string Track(const std::string& id, double stamp, double x = 5.0) {
  ExternalTrack t;
  t.id = id;
  t.stamp = stamp;
  t.x = x;
  t.y = 0.75;
  t.heading = -1.5;
  t.vx = 0.3;
  t.vy = -0.4;
  return FormatExternalMessage(t);
}

ExternalInputsSpec Both() {
  ExternalInputsSpec spec;
  spec.localisation = "udp:127.0.0.1:1";
  spec.agents = "udp:127.0.0.1:2";
  return spec;
}

class ExternalInputsTest : public ::testing::Test {
 protected:
  void OfferFix(const std::string& d, double now) {
    inputs_.Offer(ExternalSource::kLocalisation, d, d.size(), now);
  }
  void OfferTrack(const std::string& d, double now) {
    inputs_.Offer(ExternalSource::kAgents, d, d.size(), now);
  }
  InputCounters Fixes() const { return inputs_.Report().at("localisation").counts; }
  InputCounters Tracks() const { return inputs_.Report().at("agents").counts; }
  // a planning tick's input with the twin's own fix and virtual observations of both agents
  static planner::TickInput Virtual(double now) {
    planner::TickInput in;
    in.now = now;
    in.localisation = planner::LocalisationFix{now, {9.0, 9.0, 0.0}};
    in.observations = {planner::AgentObservation{now, 1, 1, 0, 0.0},
                       planner::AgentObservation{now, 2, 2, 0, 0.0}};
    return in;
  }

  ExternalInputs inputs_{Both(), {"ped", "car"}};
};

TEST_F(ExternalInputsTest, AFixReplacesTheTwinsAndNoneCameIsNoFix) {
  OfferFix(Fix(0.9, 4.0), 1.0);
  planner::TickInput in = Virtual(1.0);
  inputs_.Amend(1.0, in);
  ASSERT_TRUE(in.localisation);
  EXPECT_EQ(in.localisation->stamp, 0.9);
  EXPECT_EQ(in.localisation->pose.x, 4.0);
  planner::TickInput next = Virtual(1.02);
  inputs_.Amend(1.02, next);
  EXPECT_FALSE(next.localisation) << "the twin's own fix never mixes in";
  EXPECT_EQ(Fixes().accepted, 1u);
}

TEST_F(ExternalInputsTest, ATrackReplacesItsAgentsObservationAndTheOtherStaysVirtual) {
  OfferTrack(Track("ped", 1.0, 6.0), 1.0);
  planner::TickInput in = Virtual(1.0);
  inputs_.Amend(1.0, in);
  ASSERT_TRUE(in.observations[0]);
  EXPECT_EQ(in.observations[0]->x, 6.0);
  EXPECT_EQ(in.observations[0]->t, 1.0);
  EXPECT_DOUBLE_EQ(in.observations[0]->speed, 0.5);
  EXPECT_EQ(in.observations[0]->heading, -1.5);
  ASSERT_TRUE(in.observations[1]);
  EXPECT_EQ(in.observations[1]->x, 2.0) << "car has no track: virtual";
  // no new track of ped by the next planning tick: no observation (never the virtual one)
  planner::TickInput next = Virtual(1.1);
  inputs_.Amend(1.1, next);
  EXPECT_FALSE(next.observations[0]);
  EXPECT_TRUE(next.observations[1]);
  // a tracking tick (no observations gathered) keeps it for the planning tick
  OfferTrack(Track("ped", 1.12, 6.1), 1.12);
  planner::TickInput tracking;
  inputs_.Amend(1.12, tracking);
  EXPECT_TRUE(tracking.observations.empty());
  planner::TickInput plan = Virtual(1.2);
  inputs_.Amend(1.2, plan);
  ASSERT_TRUE(plan.observations[0]);
  EXPECT_EQ(plan.observations[0]->x, 6.1);
}

TEST_F(ExternalInputsTest, EachDropReasonIsCountedAndNothingThrows) {
  OfferFix(Fix(1.0), 1.0);
  OfferFix(Fix(1.0), 1.01);            // the same stamp again
  OfferFix(Fix(0.95), 1.01);           // older than the last
  OfferFix(Fix(0.4), 1.01);            // 0.61 s old: late
  OfferFix(Fix(1.2), 1.01);            // 0.19 s ahead
  OfferFix("{\"v\":1,", 1.01);         // malformed
  OfferFix(Track("ped", 1.01), 1.01);  // a track on the localisation input
  OfferFix(R"({"v":1,"type":"fix","stamp":1.01,"x":1e999,"y":0,"yaw":0})", 1.01);
  const std::string big(kMaxDatagramBytes + 1, ' ');
  inputs_.Offer(ExternalSource::kLocalisation, big.substr(0, 10), big.size(), 1.01);
  const InputCounters f = Fixes();
  EXPECT_EQ(f.datagrams, 9u);
  EXPECT_EQ(f.accepted, 1u);
  EXPECT_EQ(f.Dropped(DropReason::kOutOfOrder), 2u);
  EXPECT_EQ(f.Dropped(DropReason::kLate), 1u);
  EXPECT_EQ(f.Dropped(DropReason::kFuture), 1u);
  EXPECT_EQ(f.Dropped(DropReason::kMalformed), 2u);
  EXPECT_EQ(f.Dropped(DropReason::kNonFinite), 1u);
  EXPECT_EQ(f.Dropped(DropReason::kOversized), 1u);

  OfferTrack(Track("bus", 1.0), 1.0);  // no agent of the scenario
  OfferTrack(Track("ped", 1.0) + "\n" + Track("car", 0.9) + "\n" + Track("ped", 1.0), 1.0);
  OfferTrack(Track("car", -0.2), 1.0);  // 1.2 s old
  const InputCounters t = Tracks();
  EXPECT_EQ(t.datagrams, 3u);
  EXPECT_EQ(t.accepted, 2u) << "per agent in order: car's older stamp is its first";
  EXPECT_EQ(t.Dropped(DropReason::kUnknownId), 1u);
  EXPECT_EQ(t.Dropped(DropReason::kOutOfOrder), 1u);
  EXPECT_EQ(t.Dropped(DropReason::kLate), 1u);
}

// A tracker whose clock lags the run's: its first tracks are older than the virtual
// observations the stack already has of the agent (the belief takes them only in order), so
// they are dropped, but the agent's virtual observations stop at the first: once the stamps
// pass the last virtual one they are taken.
TEST_F(ExternalInputsTest, ALaggingTrackersFirstTracksAreOutOfOrderThenTaken) {
  planner::TickInput first = Virtual(0.2);
  inputs_.Amend(0.2, first);             // ped's virtual observation at t = 0.2
  OfferTrack(Track("ped", 0.05), 0.25);  // 0.2 s behind the run
  planner::TickInput next = Virtual(0.3);
  inputs_.Amend(0.3, next);
  EXPECT_FALSE(next.observations[0]) << "neither the old track nor a virtual observation";
  EXPECT_TRUE(next.observations[1]);
  OfferTrack(Track("ped", 0.15), 0.35);
  OfferTrack(Track("ped", 0.2, 7.0), 0.4);  // the last virtual one's time: in order
  planner::TickInput then = Virtual(0.4);
  inputs_.Amend(0.4, then);
  ASSERT_TRUE(then.observations[0]);
  EXPECT_EQ(then.observations[0]->x, 7.0);
  EXPECT_EQ(Tracks().Dropped(DropReason::kOutOfOrder), 2u);
  EXPECT_EQ(Tracks().accepted, 1u);
}

TEST_F(ExternalInputsTest, AStampBeforeTheRunIsLate) {
  OfferFix(Fix(-0.01), 0.1);
  OfferTrack(Track("ped", -0.01), 0.1);
  EXPECT_EQ(Fixes().Dropped(DropReason::kLate), 1u);
  EXPECT_EQ(Tracks().Dropped(DropReason::kLate), 1u);
}

TEST_F(ExternalInputsTest, NoFirstMessageWithinTheStartTimeoutIsStale) {
  planner::TickInput in;
  inputs_.Amend(ExternalInputsSpec{}.start_timeout_s - 0.02, in);
  EXPECT_FALSE(inputs_.stale());
  OfferFix("garbage", ExternalInputsSpec{}.start_timeout_s);  // something came, but nothing taken
  inputs_.Amend(ExternalInputsSpec{}.start_timeout_s, in);
  ASSERT_TRUE(inputs_.stale());
  EXPECT_EQ(*inputs_.stale(),
            "localisation udp:127.0.0.1:1: no fix in the first 2.00 s of the run (its start "
            "timeout)");
}

TEST_F(ExternalInputsTest, LocalisationGoesStaleAfterItsAge) {
  OfferTrack(Track("ped", 0.0), 0.0);
  OfferFix(Fix(0.5), 0.5);
  planner::TickInput in;
  inputs_.Amend(0.5 + ExternalInputsSpec{}.localisation_stale_s, in);
  EXPECT_FALSE(inputs_.stale()) << "exactly the age is not yet stale";
  inputs_.Amend(0.52 + ExternalInputsSpec{}.localisation_stale_s, in);
  ASSERT_TRUE(inputs_.stale());
  EXPECT_EQ(*inputs_.stale(),
            "localisation udp:127.0.0.1:1: no fix for 0.52 s (stale after 0.50 s)");
}

TEST_F(ExternalInputsTest, ATrackedAgentGoesStaleAfterItsAgeWhileOthersAreFresh) {
  OfferFix(Fix(0.0), 0.0);
  OfferTrack(Track("car", 0.0), 0.0);
  double now = 0.0;
  for (; now < 1.5; now += 0.1) {
    OfferFix(Fix(now + 0.05), now + 0.05);
    OfferTrack(Track("ped", now + 0.05), now + 0.05);
    planner::TickInput in;
    inputs_.Amend(now + 0.05, in);
    if (inputs_.stale()) break;
  }
  ASSERT_TRUE(inputs_.stale());
  EXPECT_NEAR(now + 0.05, ExternalInputsSpec{}.tracks_stale_s, 0.1 + 1e-9);
  EXPECT_NE(inputs_.stale()->find("agents udp:127.0.0.1:2: no track of car for 1.05 s"),
            std::string::npos)
      << *inputs_.stale();
}

TEST(ExternalInputsOnlyAgentsTest, WithoutLocalisationTheTwinsFixStays) {
  ExternalInputsSpec spec;
  spec.agents = "udp:127.0.0.1:2";
  ExternalInputs inputs(spec, {"ped"});
  planner::TickInput in;
  in.localisation = planner::LocalisationFix{0.0, {1.0, 2.0, 0.0}};
  inputs.Amend(0.0, in);
  EXPECT_TRUE(in.localisation);
  EXPECT_EQ(inputs.Report().count("localisation"), 0u);
  EXPECT_EQ(inputs.Report().count("agents"), 1u);
}

}  // namespace
}  // namespace ddp::twin
