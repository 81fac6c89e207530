// The reveal (twin/episode/reveal_detector.h): the first planning cycle that tells the
// futures apart after an uncertain one, once per episode; ticks without a plan, certain
// scenes and cycles after the reveal are no reveal.

#include "twin/episode/reveal_detector.h"

#include <gtest/gtest.h>

#include <limits>

namespace ddp::twin {
namespace {

using Tick = RevealDetector::Tick;
constexpr double kNever = std::numeric_limits<double>::infinity();

// A watch after a planning cycle with `futures` futures and the reveal `reveal` s ahead.
planner::StackWatch Cycle(int futures, double reveal, bool planned = true) {
  planner::StackWatch w;
  w.planned = planned;
  w.problem.futures.resize(static_cast<size_t>(futures));
  w.problem.decision.reveal_time = reveal;
  return w;
}

TEST(RevealDetector, FirstToldApartCycleAfterAnUncertainOne) {
  RevealDetector d;
  EXPECT_EQ(d.Observe(Cycle(1, kNever), 0.0), Tick::kOther);  // one future: nothing to reveal
  EXPECT_EQ(d.Observe(Cycle(2, 1.5), 0.1), Tick::kUncertain);
  EXPECT_EQ(d.Observe(Cycle(2, 1.5, false), 0.12), Tick::kOther);  // a tick without a cycle
  EXPECT_EQ(d.Observe(Cycle(2, 0.4), 0.2), Tick::kUncertain);
  EXPECT_FALSE(d.reveal_s());
  // the futures told apart: the belief dropped the other future, or the reveal time is 0
  EXPECT_EQ(d.Observe(Cycle(1, 0.0), 0.3), Tick::kReveal);
  ASSERT_TRUE(d.reveal_s());
  EXPECT_DOUBLE_EQ(*d.reveal_s(), 0.3);
  // once: later cycles, uncertain or not, change nothing
  EXPECT_EQ(d.Observe(Cycle(2, 0.8), 0.4), Tick::kOther);
  EXPECT_EQ(d.Observe(Cycle(2, 0.0), 0.5), Tick::kOther);
  EXPECT_DOUBLE_EQ(*d.reveal_s(), 0.3);
}

TEST(RevealDetector, TwoFuturesWithTheRevealNowAreAReveal) {
  RevealDetector d;
  EXPECT_EQ(d.Observe(Cycle(3, 2.0), 1.0), Tick::kUncertain);
  EXPECT_EQ(d.Observe(Cycle(3, 0.0), 1.1), Tick::kReveal);
  EXPECT_DOUBLE_EQ(*d.reveal_s(), 1.1);
}

TEST(RevealDetector, NoRevealWithoutUncertaintyFirst) {
  RevealDetector d;
  // certain from the start (a reveal time of 0 or one future): never "revealed"
  EXPECT_EQ(d.Observe(Cycle(2, 0.0), 0.0), Tick::kOther);
  EXPECT_EQ(d.Observe(Cycle(1, kNever), 0.1), Tick::kOther);
  EXPECT_EQ(d.Observe(Cycle(1, 0.0), 0.2), Tick::kOther);
  EXPECT_FALSE(d.reveal_s());
}

TEST(RevealDetector, AnUncertaintyThatNeverResolvesIsNoReveal) {
  RevealDetector d;
  EXPECT_EQ(d.Observe(Cycle(2, 3.0), 0.0), Tick::kUncertain);
  // one future left but its reveal still ahead: not told apart yet
  EXPECT_EQ(d.Observe(Cycle(1, 0.5), 0.1), Tick::kOther);
  EXPECT_FALSE(d.reveal_s());
}

}  // namespace
}  // namespace ddp::twin
