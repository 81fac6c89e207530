#include "planner/cells/approx_profile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace ddp::planner {
namespace {

constexpr double kTol = 1e-9;

Eigen::VectorXd Vec(std::vector<double> v) {
  return Eigen::Map<Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// Literal transcription of Algorithms 1–3 with recursion and sliced copies, for comparison
// with the in-place iterative implementation. Slices [a, b] are inclusive index ranges; end
// points of a slice are not checked (see approx_profile.h).
struct Reference {
  std::vector<double> lb, ub;

  std::vector<double> Interp(int a, double ya, int b, double yb) const {
    std::vector<double> p(b - a + 1);
    const double slope = (yb - ya) / (b - a);
    for (int k = a + 1; k < b; ++k) p[k - a] = ya + slope * (k - a);
    p.front() = ya;
    p.back() = yb;
    return p;
  }
  static std::vector<double> Concat(std::vector<double> first, const std::vector<double>& second) {
    first.insert(first.end(), second.begin() + 1, second.end());  // shared split point once
    return first;
  }
  std::vector<double> LowerSplit(int a, double ya, int b, double yb, bool new_split) const {
    const std::vector<double> proposal = Interp(a, ya, b, yb);
    int s_id = -1;
    double worst = 0.0;
    for (int k = a + 1; k < b; ++k) {
      const double diff = proposal[k - a] - lb[k];
      if (diff < worst) {
        worst = diff;
        s_id = k;
      }
    }
    if (s_id < 0) return new_split ? UpperSplit(a, ya, b, yb, false) : proposal;
    return Concat(UpperSplit(a, ya, s_id, lb[s_id], true), UpperSplit(s_id, lb[s_id], b, yb, true));
  }
  std::vector<double> UpperSplit(int a, double ya, int b, double yb, bool new_split) const {
    const std::vector<double> proposal = Interp(a, ya, b, yb);
    int s_id = -1;
    double worst = 0.0;
    for (int k = a + 1; k < b; ++k) {
      const double diff = ub[k] - proposal[k - a];
      if (diff < worst) {
        worst = diff;
        s_id = k;
      }
    }
    if (s_id < 0) return new_split ? LowerSplit(a, ya, b, yb, false) : proposal;
    return Concat(LowerSplit(a, ya, s_id, ub[s_id], true), LowerSplit(s_id, ub[s_id], b, yb, true));
  }
  static std::vector<double> Run(const Eigen::VectorXd& lb0, const Eigen::VectorXd& ub0,
                                 double s0) {
    const int n = static_cast<int>(lb0.size()) - 1;
    double m = std::numeric_limits<double>::infinity();
    for (int k = 1; k <= n; ++k) m = std::min(m, (ub0[k] - lb0[k]) / 2.0);
    Reference r;
    for (int k = 0; k <= n; ++k) {
      r.lb.push_back(lb0[k] + m);
      r.ub.push_back(ub0[k] - m);
    }
    return r.LowerSplit(0, s0, n, r.ub[n], true);
  }
};

// The checks every result must pass: start, end, padded bounds, margin, and linear pieces
// whose break points lie on a padded bound.
void ExpectValid(const ApproxProfile& p, const Eigen::VectorXd& lb, const Eigen::VectorXd& ub,
                 double s0) {
  const int n = static_cast<int>(lb.size()) - 1;
  ASSERT_EQ(p.s.size(), n + 1);
  double half = std::numeric_limits<double>::infinity();
  for (int k = 1; k <= n; ++k) half = std::min(half, (ub[k] - lb[k]) / 2.0);
  EXPECT_EQ(p.margin, half);
  EXPECT_EQ(p.s[0], s0);
  EXPECT_EQ(p.s[n], ub[n] - p.margin);
  for (int k = 1; k <= n; ++k) {
    ASSERT_GE(p.s[k], lb[k] + p.margin - kTol) << "step " << k;
    ASSERT_LE(p.s[k], ub[k] - p.margin + kTol) << "step " << k;
  }
  for (int k = 1; k < n; ++k) {
    const double bend = p.s[k + 1] - 2.0 * p.s[k] + p.s[k - 1];
    const double scale = 1.0 + std::abs(p.s[k + 1]) + std::abs(p.s[k - 1]);
    if (std::abs(bend) > 1e-9 * scale) {
      const bool on_bound = std::abs(p.s[k] - (lb[k] + p.margin)) <= kTol ||
                            std::abs(p.s[k] - (ub[k] - p.margin)) <= kTol;
      ASSERT_TRUE(on_bound) << "break at step " << k << " is not a split point on a bound";
    }
  }
}

void ExpectMatchesReference(const ApproxProfile& p, const Eigen::VectorXd& lb,
                            const Eigen::VectorXd& ub, double s0) {
  const std::vector<double> ref = Reference::Run(lb, ub, s0);
  ASSERT_EQ(static_cast<Eigen::Index>(ref.size()), p.s.size());
  for (size_t k = 0; k < ref.size(); ++k) ASSERT_EQ(p.s[k], ref[k]) << "step " << k;
}

TEST(ApproxProfileTest, FreeCorridorGivesStraightLineToPaddedUpperEnd) {
  // lb = 2k, ub = 10 + k: narrowest at the end (half-width 2.5), padded corridor
  // [2k + 2.5, 7.5 + k]; the line from (0, 5) to (5, 12.5) stays inside it at every step
  const int n = 5;
  Eigen::VectorXd lb(n + 1), ub(n + 1);
  for (int k = 0; k <= n; ++k) {
    lb[k] = 2.0 * k;
    ub[k] = 10.0 + k;
  }
  const auto p = ApproximateProfile(lb, ub, 5.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_DOUBLE_EQ(p->margin, 2.5);
  for (int k = 0; k <= n; ++k) EXPECT_NEAR(p->s[k], 5.0 + 1.5 * k, 1e-12);
  ExpectValid(*p, lb, ub, 5.0);
}

TEST(ApproxProfileTest, StepInLowerBoundForcesLowerSplits) {
  // must be past an obstacle from step 3: margin 3.5, padded lb [., 3.5, 3.5, 6.5, 6.5],
  // padded ub 6.5. Line 1.625k violates lb most at k=1 → split at (1, 3.5); then the piece
  // (1, 3.5)→(4, 6.5) passes ub but violates lb at k=3 → split at (3, 6.5).
  const Eigen::VectorXd lb = Vec({0, 0, 0, 3, 3});
  const Eigen::VectorXd ub = Vec({10, 10, 10, 10, 10});
  const auto p = ApproximateProfile(lb, ub, 0.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_DOUBLE_EQ(p->margin, 3.5);
  const Eigen::VectorXd want = Vec({0.0, 3.5, 5.0, 6.5, 6.5});
  EXPECT_TRUE(p->s.isApprox(want, 1e-12)) << p->s.transpose();
  ExpectValid(*p, lb, ub, 0.0);
}

TEST(ApproxProfileTest, LowUpperBoundForcesUpperSplit) {
  // must stay behind an obstacle until step 2: margin 0.5, padded ub [., 0.5, 0.5, 9.5, 9.5].
  // Line 2.375k passes lb, violates ub most at k=2 → split at (2, 0.5); the first half then
  // violates the padded lb 0.5 at k=1 → split at (1, 0.5).
  const Eigen::VectorXd lb = Vec({0, 0, 0, 0, 0});
  const Eigen::VectorXd ub = Vec({1, 1, 1, 10, 10});
  const auto p = ApproximateProfile(lb, ub, 0.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_DOUBLE_EQ(p->margin, 0.5);
  const Eigen::VectorXd want = Vec({0.0, 0.5, 0.5, 5.0, 9.5});
  EXPECT_TRUE(p->s.isApprox(want, 1e-12)) << p->s.transpose();
  ExpectValid(*p, lb, ub, 0.0);
}

TEST(ApproxProfileTest, StartOutsidePaddedBoundsIsKeptAndNotChecked) {
  const Eigen::VectorXd lb = Vec({0, 2, 4, 6});
  const Eigen::VectorXd ub = Vec({1, 4, 6, 8});
  const auto p = ApproximateProfile(lb, ub, -3.0);  // far behind the padded corridor
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->s[0], -3.0);
  ExpectValid(*p, lb, ub, -3.0);
  ExpectMatchesReference(*p, lb, ub, -3.0);
}

TEST(ApproxProfileTest, SingleStepHorizon) {
  const auto p = ApproximateProfile(Vec({0, 1}), Vec({0, 3}), 0.5);
  ASSERT_TRUE(p.has_value());
  EXPECT_DOUBLE_EQ(p->margin, 1.0);
  EXPECT_EQ(p->s[0], 0.5);
  EXPECT_EQ(p->s[1], 2.0);
}

TEST(ApproxProfileTest, ZeroWidthCorridorIsFollowedExactly) {
  Eigen::VectorXd lb(21);
  for (int k = 0; k <= 20; ++k) lb[k] = std::floor(k / 3.0) * 0.7 + 0.01 * k;
  const auto p = ApproximateProfile(lb, lb, 0.0);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->margin, 0.0);
  for (int k = 1; k <= 20; ++k) EXPECT_NEAR(p->s[k], lb[k], kTol);
  ExpectMatchesReference(*p, lb, lb, 0.0);
}

TEST(ApproxProfileTest, CrossingBoundsGiveNothing) {
  EXPECT_FALSE(ApproximateProfile(Vec({0, 0, 5, 5}), Vec({9, 9, 4.9, 9}), 0.0).has_value());
  // a crossing at step 0 is not checked
  EXPECT_TRUE(ApproximateProfile(Vec({5, 0, 0}), Vec({0, 9, 9}), 0.0).has_value());
}

TEST(ApproxProfileTest, RejectsBadInput) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ApproximateProfile(Vec({0, 0}), Vec({1, 1, 1}), 0.0), std::invalid_argument);
  EXPECT_THROW(ApproximateProfile(Vec({0}), Vec({1}), 0.0), std::invalid_argument);
  EXPECT_THROW(ApproximateProfile(Vec({0, 0}), Vec({1, inf}), 0.0), std::invalid_argument);
  EXPECT_THROW(ApproximateProfile(Vec({0, NAN}), Vec({1, 1}), 0.0), std::invalid_argument);
  EXPECT_THROW(ApproximateProfile(Vec({0, 0}), Vec({1, 1}), NAN), std::invalid_argument);
  try {
    ApproximateProfile(Vec({0, 0, 0}), Vec({1, 1, inf}), 0.0);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("ub[2]"), std::string::npos) << e.what();
  }
}

// Random monotone bounds built like a basin's: a kinematic envelope and a few agent steps.
void RandomMonotone(std::mt19937& rng, int n, Eigen::VectorXd* lb, Eigen::VectorXd* ub) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  lb->resize(n + 1);
  ub->resize(n + 1);
  double l = u(rng) * 2.0;
  double h = l + u(rng) * 3.0;
  for (int k = 0; k <= n; ++k) {
    // lower bound jumps when the ego must be past an agent; upper creeps with the envelope
    if (u(rng) < 0.15) l += u(rng) * 4.0;
    l += u(rng) * 0.2;
    h = std::max(h + u(rng) * 0.6 + (u(rng) < 0.1 ? u(rng) * 5.0 : 0.0), l);
    (*lb)[k] = l;
    (*ub)[k] = h;
  }
}

// Interleaved stairs: a narrow pass where every step bends the profile (the appendix's O(T²)).
void Staircase(std::mt19937& rng, int n, double width, Eigen::VectorXd* lb, Eigen::VectorXd* ub) {
  std::uniform_int_distribution<int> tread(1, 4);
  std::uniform_real_distribution<double> rise(0.5, 3.0);
  lb->resize(n + 1);
  ub->resize(n + 1);
  double level = 0.0;
  int k = 0;
  while (k <= n) {
    const int len = tread(rng);
    const double r = rise(rng);
    for (int j = 0; j < len && k <= n; ++j, ++k) {
      (*lb)[k] = level;              // the lower stair rises at the start of a tread
      (*ub)[k] = level + r + width;  // the upper stair already sits one riser higher
    }
    level += r;
  }
  for (int i = 1; i <= n; ++i) (*ub)[i] = std::max((*ub)[i], (*ub)[i - 1]);
}

TEST(ApproxProfileTest, PropertyRandomMonotoneBounds) {
  std::mt19937 rng(20240611);
  std::uniform_int_distribution<int> steps(1, 120);
  std::uniform_real_distribution<double> start(-2.0, 6.0);
  int feasible = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int n = steps(rng);
    Eigen::VectorXd lb, ub;
    RandomMonotone(rng, n, &lb, &ub);
    const double s0 = start(rng);
    const auto p = ApproximateProfile(lb, ub, s0);
    ASSERT_TRUE(p.has_value()) << "trial " << trial;  // lb ≤ ub everywhere by construction
    ++feasible;
    ExpectValid(*p, lb, ub, s0);
    ExpectMatchesReference(*p, lb, ub, s0);
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(feasible, 4000);
}

TEST(ApproxProfileTest, PropertyAdversarialStaircases) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> width(0.0, 0.3);
  for (int trial = 0; trial < 1500; ++trial) {
    const int n = 10 + trial % 110;
    Eigen::VectorXd lb, ub;
    Staircase(rng, n, width(rng), &lb, &ub);
    const auto p = ApproximateProfile(lb, ub, 0.0);
    ASSERT_TRUE(p.has_value());
    ExpectValid(*p, lb, ub, 0.0);
    ExpectMatchesReference(*p, lb, ub, 0.0);
    if (HasFatalFailure()) return;
  }
}

TEST(ApproxProfileTest, PropertyRandomCrossingBoundsGiveNothing) {
  std::mt19937 rng(99);
  std::uniform_int_distribution<int> steps(1, 60);
  for (int trial = 0; trial < 1000; ++trial) {
    const int n = steps(rng);
    Eigen::VectorXd lb, ub;
    RandomMonotone(rng, n, &lb, &ub);
    const int k = std::uniform_int_distribution<int>(1, n)(rng);
    ub[k] = lb[k] - 1e-6;  // one crossing at a checked step
    EXPECT_FALSE(ApproximateProfile(lb, ub, 0.0).has_value());
  }
}

}  // namespace
}  // namespace ddp::planner
