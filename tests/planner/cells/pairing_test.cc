#include "planner/cells/pairing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <stdexcept>
#include <vector>

namespace ddp::planner {
namespace {

constexpr int kSteps = 40;

// Three basins of a scene at dt = 0.1: yield to an agent, pass between two, pass in front.
Eigen::VectorXd Base(int which) {
  Eigen::VectorXd s(kSteps + 1);
  for (int k = 0; k <= kSteps; ++k) {
    const double t = 0.1 * k;
    switch (which) {
      case 0:
        s[k] = 1.5 * t - 0.2 * t * t;
        break;
      case 1:
        s[k] = 1.5 * t;
        break;
      default:
        s[k] = 1.5 * t + 0.3 * t * t;
        break;
    }
  }
  return s;
}

// The same basin seen in another future: its bounds differ a little, so its profile too.
Eigen::VectorXd Perturbed(int which, std::mt19937& rng) {
  std::uniform_real_distribution<double> amp(-0.25, 0.25), phase(0.0, 6.28);
  const double a = amp(rng), b = amp(rng), ph = phase(rng);
  Eigen::VectorXd s = Base(which);
  for (int k = 1; k <= kSteps; ++k) s[k] += a * k / kSteps + b * std::sin(0.3 * k + ph);
  return s;
}

TEST(PairingTest, ProfileDistanceIsEuclidean) {
  Eigen::VectorXd a(3), b(3);
  a << 0, 1, 2;
  b << 0, 4, 6;
  EXPECT_DOUBLE_EQ(ProfileDistance(a, b), 5.0);
  EXPECT_THROW(ProfileDistance(a, Eigen::VectorXd::Zero(2)), std::invalid_argument);
}

TEST(PairingTest, AppendixCasePairsCorrespondingBasins) {
  // k = 5 agents, m = 4 futures with c̄ = 3 basins each; the basins are listed in a different
  // order in each future and their profiles differ slightly from future to future
  std::mt19937 rng(5);
  const int m = 4;
  std::vector<std::vector<Eigen::VectorXd>> profiles(m);
  std::vector<std::vector<int>> base_of(m);  // base_of[f][b]: which base basin b of f is
  for (int f = 0; f < m; ++f) {
    base_of[f] = {0, 1, 2};
    std::shuffle(base_of[f].begin(), base_of[f].end(), rng);
    for (int b = 0; b < 3; ++b) profiles[f].push_back(Perturbed(base_of[f][b], rng));
  }
  ASSERT_NE(base_of[0], base_of[1]);  // the pairing cannot just match indices

  const std::vector<BasinCombination> paired = PairClosestBasins(profiles);
  ASSERT_EQ(paired.size(), 3u);
  std::set<int> bases;
  for (const BasinCombination& c : paired) {
    ASSERT_EQ(c.size(), static_cast<size_t>(m));
    const int base = base_of[0][c[0]];
    for (int f = 1; f < m; ++f) EXPECT_EQ(base_of[f][c[f]], base) << "future " << f;
    bases.insert(base);
  }
  EXPECT_EQ(bases.size(), 3u);
  // first seen order: reference future 0, its basins in index order
  for (int b = 0; b < 3; ++b) EXPECT_EQ(paired[b][0], b);

  bool truncated = true;
  const auto all = AllBasinCombinations({3, 3, 3, 3}, 1000, &truncated);
  EXPECT_EQ(all.size(), 81u);
  EXPECT_FALSE(truncated);
  for (const BasinCombination& c : paired) {
    EXPECT_NE(std::find(all.begin(), all.end(), c), all.end());
  }
}

TEST(PairingTest, BasinsThatDoNotMatchExactlyStillPair) {
  // future 3 lost the middle basin: the middle basin of the others pairs with a neighbour,
  // and future 3's own basins as references add nothing new
  std::mt19937 rng(9);
  std::vector<std::vector<Eigen::VectorXd>> profiles(4);
  for (int f = 0; f < 3; ++f) {
    for (int b = 0; b < 3; ++b) profiles[f].push_back(Perturbed(b, rng));
  }
  profiles[3] = {Perturbed(0, rng), Perturbed(2, rng)};
  const auto paired = PairClosestBasins(profiles);
  ASSERT_EQ(paired.size(), 3u);
  EXPECT_EQ(paired[0], (BasinCombination{0, 0, 0, 0}));
  EXPECT_EQ(paired[2], (BasinCombination{2, 2, 2, 1}));
  EXPECT_EQ((std::vector<int>(paired[1].begin(), paired[1].begin() + 3)),
            (std::vector<int>{1, 1, 1}));
}

TEST(PairingTest, ReferencesFromEveryFutureAddTheirOwnClosest) {
  // future 0: one basin between future 1's two; future 1's basins each pick it
  Eigen::VectorXd mid = Eigen::VectorXd::Constant(3, 1.0);
  Eigen::VectorXd lo = Eigen::VectorXd::Constant(3, 0.0);
  Eigen::VectorXd hi = Eigen::VectorXd::Constant(3, 3.0);
  const auto paired = PairClosestBasins({{mid}, {lo, hi}});
  ASSERT_EQ(paired.size(), 2u);
  EXPECT_EQ(paired[0], (BasinCombination{0, 0}));  // from future 0: lo is closer than hi
  EXPECT_EQ(paired[1], (BasinCombination{0, 1}));  // from future 1 basin 1
}

TEST(PairingTest, TiesPickTheLowestIndex) {
  Eigen::VectorXd ref = Eigen::VectorXd::Constant(4, 1.0);
  Eigen::VectorXd a = Eigen::VectorXd::Constant(4, 0.0);
  Eigen::VectorXd b = Eigen::VectorXd::Constant(4, 2.0);
  // a and b are equidistant from ref, and identical profiles c, c tie exactly
  const auto paired = PairClosestBasins({{ref}, {b, a}, {a, a}});
  ASSERT_FALSE(paired.empty());
  EXPECT_EQ(paired[0], (BasinCombination{0, 0, 0}));
}

TEST(PairingTest, EmptyFutureOrNoFutureGivesNothing) {
  Eigen::VectorXd p = Eigen::VectorXd::Zero(5);
  EXPECT_TRUE(PairClosestBasins({{p, p}, {}, {p}}).empty());
  EXPECT_TRUE(PairClosestBasins({}).empty());
  EXPECT_THROW(PairClosestBasins({{p}, {Eigen::VectorXd::Zero(4)}}), std::invalid_argument);
}

TEST(PairingTest, ExhaustiveCombinationsAreLexicographicAndCapped) {
  bool truncated = true;
  const auto all = AllBasinCombinations({2, 1, 3}, 100, &truncated);
  EXPECT_FALSE(truncated);
  const std::vector<BasinCombination> want = {{0, 0, 0}, {0, 0, 1}, {0, 0, 2},
                                              {1, 0, 0}, {1, 0, 1}, {1, 0, 2}};
  EXPECT_EQ(all, want);

  const auto four = AllBasinCombinations({3, 3, 3, 3}, 81, &truncated);
  EXPECT_EQ(four.size(), 81u);
  EXPECT_FALSE(truncated);  // exactly at the cap is complete
  EXPECT_TRUE(std::is_sorted(four.begin(), four.end()));
  EXPECT_EQ(std::set<BasinCombination>(four.begin(), four.end()).size(), 81u);

  const auto capped = AllBasinCombinations({3, 3, 3, 3}, 10, &truncated);
  EXPECT_TRUE(truncated);
  EXPECT_EQ(capped, std::vector<BasinCombination>(four.begin(), four.begin() + 10));
  EXPECT_TRUE(AllBasinCombinations({3, 3}, 0, &truncated).empty());
  EXPECT_TRUE(truncated);
  EXPECT_EQ(AllBasinCombinations({4}, 2, nullptr).size(), 2u);  // null flag is allowed
}

TEST(PairingTest, ExhaustiveWithEmptyFutureIsEmpty) {
  bool truncated = true;
  EXPECT_TRUE(AllBasinCombinations({2, 0, 3}, 100, &truncated).empty());
  EXPECT_FALSE(truncated);
  EXPECT_TRUE(AllBasinCombinations({}, 100, &truncated).empty());
  EXPECT_THROW(AllBasinCombinations({2, -1}, 100, &truncated), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::planner
