#include "planner/cells/obstacle_steps.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace ddp::planner {
namespace {

const Horizon kH{0.1, 50};
const Limits kLim{3.0, -3.0, 2.0, -10.0, 10.0};
constexpr double kInf = std::numeric_limits<double>::infinity();

ObstacleSteps Steps(const StObstacle& o) { return StepIntervals(o, kH, kLim); }

// index of step k in os, or -1
int Find(const ObstacleSteps& os, int k) {
  for (size_t i = 0; i < os.steps.size(); ++i) {
    if (os.steps[i] == k) return static_cast<int>(i);
  }
  return -1;
}

TEST(ObstacleStepsTest, RollbackIsTheWorstSubStepDipOfTheSpeed) {
  // v_k = v_{k+1} = 0 with a_k = −j·dt/2: s(t) = s_k − j·t²·dt/4 + j·t³/6 returns to s_k at dt
  // after rolling back j·dt³/12 (its minimum, at t = dt)
  const double j = kLim.j_max, dt = kH.dt;
  double worst = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const double t = dt * i / 1000;
    worst = std::min(worst, -j * t * t * dt / 4 + j * t * t * t / 6);
  }
  EXPECT_NEAR(-worst, SubStepRollback(kH, kLim), 1e-12);
  EXPECT_NEAR(SubStepRollback(kH, kLim), 10.0 * 1e-3 / 12, 1e-15);
}

TEST(ObstacleStepsTest, RectangleOnTheGridGivesItsStepsTightenedByTheRollback) {
  const ObstacleSteps os = Steps(StObstacle::Rectangle("a", 0.3, 0.5, 1.0, 2.0));
  ASSERT_EQ(os.steps, (std::vector<int>{3, 4, 5}));
  const double d = SubStepRollback(kH, kLim);
  for (const SInterval& iv : os.intervals) {
    EXPECT_DOUBLE_EQ(iv.lo, 1.0 - d);
    EXPECT_DOUBLE_EQ(iv.hi, 2.0 + d);
  }
  EXPECT_TRUE(Steps(StObstacle::Rectangle("a", 9.0, 9.5, 1.0, 2.0)).steps.empty());
}

// The gap the samples left: a rectangle from 0.25 s to 0.45 s constrained only steps 3 and 4
// (0.3 s, 0.4 s); the ego passing before it at step 2 or yielding up to step 5 is bound too.
TEST(ObstacleStepsTest, RectangleOffTheGridBindsTheStepsAroundIt) {
  const ObstacleSteps os = Steps(StObstacle::Rectangle("a", 0.25, 0.45, 1.0, 2.0));
  ASSERT_EQ(os.steps, (std::vector<int>{2, 3, 4, 5}));
  const double d = SubStepRollback(kH, kLim);
  EXPECT_EQ(os.intervals[0].lo, kInf);            // step 2: yield window (0.1, 0.2] misses it
  EXPECT_DOUBLE_EQ(os.intervals[0].hi, 2.0 + d);  // but passing at 0.2 must clear 0.25..0.3
  EXPECT_DOUBLE_EQ(os.intervals[3].lo, 1.0 - d);  // step 5: yielding covers 0.4..0.45
  EXPECT_EQ(os.intervals[3].hi, -kInf);
}

TEST(ObstacleStepsTest, InstantsBindTheStepsWhoseWindowsHoldThem) {
  const ObstacleSteps on = Steps(StObstacle::Rectangle("a", 0.5, 0.5, 1.0, 2.0));
  ASSERT_EQ(on.steps, (std::vector<int>{5}));
  EXPECT_LT(on.intervals[0].lo, kInf);
  EXPECT_GT(on.intervals[0].hi, -kInf);
  // 0.55 s: yielding at step 6 (window (0.5, 0.6]), passing at step 5 (window [0.5, 0.6))
  const ObstacleSteps off = Steps(StObstacle::Rectangle("a", 0.55, 0.55, 1.0, 2.0));
  ASSERT_EQ(off.steps, (std::vector<int>{5, 6}));
  EXPECT_EQ(off.intervals[0].lo, kInf);
  EXPECT_GT(off.intervals[0].hi, -kInf);
  EXPECT_LT(off.intervals[1].lo, kInf);
  EXPECT_EQ(off.intervals[1].hi, -kInf);
}

TEST(ObstacleStepsTest, AMovingBandBindsEachStepWithItsMotionOverTheStep) {
  // s_lo = 1 + 2t, s_hi = 2 + 2t for t in [0, 1]
  const ObstacleSteps os = Steps(StObstacle{"a", {{0.0, 1.0, 2.0}, {1.0, 3.0, 4.0}}});
  ASSERT_EQ(os.steps.size(), 11u);
  const double d = SubStepRollback(kH, kLim);
  for (int k = 0; k <= 10; ++k) {
    const int i = Find(os, k);
    ASSERT_GE(i, 0);
    // yielding: the lowest s_lo over (t_{k−1}, t_k] is at its start; passing: the highest
    // s_hi over [t_k, t_{k+1}) at its end (the span ends at 1.0 s)
    const double lo = k == 0 ? 1.0 : 1.0 + 2 * (k - 1) * kH.dt;
    const double hi = k == 10 ? 4.0 : 2.0 + 2 * (k + 1) * kH.dt;
    EXPECT_NEAR(os.intervals[i].lo, lo - d, 1e-12) << k;
    EXPECT_NEAR(os.intervals[i].hi, hi + d, 1e-12) << k;
  }
}

TEST(ObstacleStepsTest, ABandSampleInsideAStepCounts) {
  // a peak between the steps at 0.25 s, which sampling at 0.2 and 0.3 s does not see
  const ObstacleSteps os =
      Steps(StObstacle{"a", {{0.2, 1.0, 2.0}, {0.25, 0.5, 3.0}, {0.3, 1.0, 2.0}}});
  const double d = SubStepRollback(kH, kLim);
  const int i2 = Find(os, 2), i3 = Find(os, 3);
  ASSERT_GE(i2, 0);
  ASSERT_GE(i3, 0);
  EXPECT_DOUBLE_EQ(os.intervals[i2].hi, 3.0 + d);
  EXPECT_DOUBLE_EQ(os.intervals[i3].lo, 0.5 - d);
}

TEST(ObstacleStepsTest, TheHorizonsEndsAreInstants) {
  // ends at t = 0: only step 0, both sides; nothing of the past binds step 0 beyond t_0
  const ObstacleSteps past = Steps(StObstacle::Rectangle("a", -1.0, 0.0, 1.0, 2.0));
  ASSERT_EQ(past.steps, (std::vector<int>{0}));
  // from t_N on: step N only; beyond the horizon: nothing
  const ObstacleSteps end = Steps(StObstacle::Rectangle("a", 5.0, 6.0, 1.0, 2.0));
  ASSERT_EQ(end.steps, (std::vector<int>{50}));
  EXPECT_TRUE(Steps(StObstacle::Rectangle("a", 5.05, 6.0, 1.0, 2.0)).steps.empty());
}

TEST(ObstacleStepsTest, HugeTimeSpansStillConstrainTheHorizon) {
  // t1 = 1e10 s ("forever") must not overflow the step index and vanish
  const ObstacleSteps os = Steps(StObstacle::Rectangle("a", 0.5, 1e10, 3.0, 5.0));
  ASSERT_FALSE(os.steps.empty());
  EXPECT_EQ(os.steps.front(), 5);
  EXPECT_EQ(os.steps.back(), kH.steps);
  EXPECT_TRUE(Steps(StObstacle::Rectangle("a", -1e10, -1e9, 3.0, 5.0)).steps.empty());
}

// Every instant of the span within the horizon binds one step on each side, by at least the
// band there: the windows (t_{k−1}, t_k] and [t_k, t_{k+1}) cover the horizon.
TEST(ObstacleStepsTest, EveryInstantIsCoveredOnBothSides) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double d = SubStepRollback(kH, kLim);
  for (int trial = 0; trial < 200; ++trial) {
    StObstacle o{"a", {}};
    double t = -0.5 + 6.0 * u(rng);
    const int samples = 1 + static_cast<int>(6 * u(rng));
    for (int i = 0; i < samples; ++i) {
      const double lo = 10 * u(rng);
      o.samples.push_back({t, lo, lo + 2 * u(rng)});
      t += 0.01 + 0.5 * u(rng);
    }
    const ObstacleSteps os = Steps(o);
    for (int i = 0; i <= 5000; ++i) {
      const double tt = i * 1e-3;
      const std::optional<SInterval> iv = o.BlockedAt(tt);
      if (!iv || tt < o.t_begin() || tt > o.t_end()) continue;
      const int ky = static_cast<int>(std::ceil(tt / kH.dt - 1e-9));
      const int kp = static_cast<int>(std::floor(tt / kH.dt + 1e-9));
      const int iy = Find(os, ky), ip = Find(os, kp);
      ASSERT_GE(iy, 0) << trial << " t=" << tt;
      ASSERT_GE(ip, 0) << trial << " t=" << tt;
      EXPECT_LE(os.intervals[iy].lo, iv->lo - d + 1e-9) << trial << " t=" << tt;
      EXPECT_GE(os.intervals[ip].hi, iv->hi + d - 1e-9) << trial << " t=" << tt;
    }
  }
}

}  // namespace
}  // namespace ddp::planner
