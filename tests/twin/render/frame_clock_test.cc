#include "twin/render/frame_clock.h"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>

namespace ddp::twin::render {
namespace {

TEST(FrameClockTest, FramesTakeTheNearestPhysicsStep) {
  const FrameClock clock(30.0, 0.002);
  EXPECT_EQ(clock.StepOfFrame(0), 0);
  EXPECT_EQ(clock.StepOfFrame(1), 17);  // 33.3 ms -> 34 ms
  EXPECT_EQ(clock.StepOfFrame(3), 50);  // 100 ms exactly
  EXPECT_EQ(clock.StepOfFrame(30), 500);
  // gaps of 16 or 17 steps (32 / 34 ms), never the 10 / 20 of 50 Hz ticks
  std::set<long long> gaps;
  for (int k = 1; k < 3000; ++k) gaps.insert(clock.StepOfFrame(k) - clock.StepOfFrame(k - 1));
  EXPECT_EQ(gaps, (std::set<long long>{16, 17}));
}

TEST(FrameClockTest, FirstFrameAtOrAfterInvertsStepOfFrame) {
  for (const double fps : {24.0, 25.0, 30.0, 60.0, 1000.0}) {
    const FrameClock clock(fps, 0.002);
    for (long long step = 0; step < 5000; ++step) {
      const long long k = clock.FirstFrameAtOrAfter(step);
      ASSERT_GE(clock.StepOfFrame(k), step) << fps << " " << step;
      if (k > 0) {
        ASSERT_LT(clock.StepOfFrame(k - 1), step) << fps << " " << step;
      }
    }
  }
}

TEST(FrameClockTest, FrameCountIsDurationTimesFps) {
  const FrameClock clock(30.0, 0.002);
  EXPECT_EQ(clock.FrameCount(10.0), 300);
  EXPECT_EQ(clock.FrameCount(14.0), 420);
  EXPECT_EQ(clock.FrameCount(8.37), 252);  // frames starting before the end
  EXPECT_EQ(clock.FrameCount(0.0), 0);
  EXPECT_DOUBLE_EQ(clock.TimeOfFrame(45), 1.5);
  EXPECT_EQ(clock.StepAt(1.5), 750);
}

TEST(FrameClockTest, RejectsNonPositiveRates) {
  EXPECT_THROW(FrameClock(0.0, 0.002), std::invalid_argument);
  EXPECT_THROW(FrameClock(30.0, 0.0), std::invalid_argument);
  EXPECT_THROW(FrameClock(-1.0, 0.002), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::twin::render
