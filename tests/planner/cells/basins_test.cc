#include "planner/cells/basins.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ddp::planner {
namespace {

const Horizon kH{0.1, 50};
const Limits kLim{3.0, -3.0, 2.0, -10.0, 10.0};

BasinSet Enumerate(const Future& f, EgoState x0 = {0.0, 1.5, 0.0}, int cap = 64) {
  return EnumerateBasins(f, kH, x0, kLim, ComputeReachEnvelope(kH, x0, kLim), {cap});
}

TEST(BasinsTest, NoObstacleGivesOneUnboundedBasin) {
  const BasinSet set = Enumerate(Future{"free", 1.0, {}});
  ASSERT_EQ(set.basins.size(), 1u);
  EXPECT_TRUE(std::isinf(set.basins[0].ub[kH.steps]));
  EXPECT_EQ(set.cut, 0);
}

TEST(BasinsTest, ReachableObstacleGivesBeforeAndAfter) {
  // at 1.5 m/s the ego can be past 4 m by t = 2 s or stop short of 3 m
  const BasinSet set =
      Enumerate(Future{"f", 1.0, {StObstacle::Rectangle("a", 2.0, 3.0, 3.0, 4.0)}});
  ASSERT_EQ(set.basins.size(), 2u);
  EXPECT_EQ(set.basins[0].decisions[0], Side::kAfter);  // yield is enumerated first
  EXPECT_EQ(set.basins[1].decisions[0], Side::kBefore);
  // "after": s ≤ 3 until t = 3 s, and by monotonicity before it as well; tightened by the
  // sub-step rollback δ (obstacle_steps.h) so that s(t) holds between the steps too
  const double delta = SubStepRollback(kH, kLim);
  EXPECT_DOUBLE_EQ(set.basins[0].ub[0], 3.0 - delta);
  EXPECT_DOUBLE_EQ(set.basins[0].ub[30], 3.0 - delta);
  EXPECT_TRUE(std::isinf(set.basins[0].ub[31]));
  // "before": s ≥ 4 from t = 2 s on, by monotonicity also after the obstacle is gone
  EXPECT_DOUBLE_EQ(set.basins[1].lb[20], 4.0 + delta);
  EXPECT_DOUBLE_EQ(set.basins[1].lb[50], 4.0 + delta);
}

TEST(BasinsTest, UnreachableSidesArePruned) {
  // passing 12 m by t = 1 s is beyond v_max; stopping before 0.1 m from 1.5 m/s is impossible
  const BasinSet ahead =
      Enumerate(Future{"f", 1.0, {StObstacle::Rectangle("a", 1.0, 2.0, 5.0, 12.0)}});
  ASSERT_EQ(ahead.basins.size(), 1u);
  EXPECT_EQ(ahead.basins[0].decisions[0], Side::kAfter);
  const BasinSet behind =
      Enumerate(Future{"f", 1.0, {StObstacle::Rectangle("a", 1.0, 2.0, 0.1, 0.4)}});
  ASSERT_EQ(behind.basins.size(), 1u);
  EXPECT_EQ(behind.basins[0].decisions[0], Side::kBefore);
  // both sides impossible: no basin
  EXPECT_TRUE(Enumerate(Future{"f", 1.0, {StObstacle::Rectangle("a", 0.5, 3.0, 0.3, 20.0)}})
                  .basins.empty());
}

TEST(BasinsTest, BoundsAreMonotoneAndNonEmpty) {
  Future f{"f", 1.0, {}};
  f.obstacles.push_back(StObstacle::Rectangle("a", 1.0, 1.5, 2.0, 2.5));
  f.obstacles.push_back(StObstacle{"b", {{2.0, 4.0, 4.5}, {3.0, 5.0, 5.5}}});
  f.obstacles.push_back(StObstacle::Rectangle("c", 3.5, 4.0, 6.0, 7.0));
  const BasinSet set = Enumerate(f);
  ASSERT_FALSE(set.basins.empty());
  for (const Basin& b : set.basins) {
    ASSERT_EQ(b.decisions.size(), 3u);
    for (int k = 1; k <= kH.steps; ++k) {
      EXPECT_GE(b.lb[k], b.lb[k - 1]);
      EXPECT_GE(b.ub[k], b.ub[k - 1]);
      EXPECT_LE(b.lb[k], b.ub[k]);
    }
  }
}

// The appendix's "frogger" scene: k agents crossing one after another, each passable before
// or after, give 2^k basins; the cap stops the enumeration and says what it cut.
TEST(BasinsTest, FroggerIsExponentialAndTheCapReportsWhatItCut) {
  Future f{"frogger", 1.0, {}};
  const int k = 6;
  for (int i = 0; i < k; ++i) {
    const double t = 0.6 + 0.7 * i;
    const double s = 1.0 + 2.0 * i;
    // a narrow crossing at (t, s): the ego can be just ahead or just behind each one
    f.obstacles.push_back(StObstacle::Rectangle("a" + std::to_string(i), t, t + 0.1, s, s + 0.05));
  }
  const BasinSet all = Enumerate(f, {0.0, 2.0, 0.0}, 1 << 12);
  EXPECT_EQ(static_cast<int>(all.basins.size()), 1 << k);  // every side of every agent
  EXPECT_EQ(all.cut, 0);
  const BasinSet capped = Enumerate(f, {0.0, 2.0, 0.0}, 4);
  EXPECT_EQ(capped.basins.size(), 4u);
  EXPECT_GT(capped.cut, 0);
}

// Found in review: dead ends at the last obstacle made the search visit every assignment.
TEST(BasinsTest, DeadEndsAreBoundedByTheNodeBudget) {
  Future f{"f", 1.0, {}};
  for (int i = 0; i < 30; ++i) {
    const double t = 0.1 * (i + 1), s = 0.15 * (i + 1);
    f.obstacles.push_back(StObstacle::Rectangle("n" + std::to_string(i), t, t, s, s + 0.01));
  }
  // a late obstacle that only a narrow band of the earlier choices can pass
  f.obstacles.push_back(StObstacle::Rectangle("late", 4.9, 5.0, 2.0, 30.0));
  const BasinSet set = Enumerate(f, {0.0, 1.5, 0.0}, 64);
  EXPECT_GT(set.cut, 0);  // the budget, not 2^30 nodes, ended it
  // and an obstacle neither side of which is viable on its own ends it at once
  f.obstacles.back() = StObstacle::Rectangle("wall", 5.0, 5.0, -1e6, 1e6);
  const BasinSet none = Enumerate(f, {0.0, 1.5, 0.0}, 64);
  EXPECT_TRUE(none.basins.empty());
  EXPECT_EQ(none.cut, 0);
}

}  // namespace
}  // namespace ddp::planner
