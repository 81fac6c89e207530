#pragma once

/// @file
/// Pairing of basins (constraint sets) across futures (paper §IV "Pairing constraint sets",
/// appendix "Visualization of Computational Complexity"): instead of every combination of one
/// basin per future (c̄^m multi-future problems), combine each basin with the basins of the
/// other futures whose approximate profiles (Algorithm 1) are closest to it (O(c̄) problems).

#include <Eigen/Dense>
#include <cstddef>
#include <vector>

namespace ddp::planner {

/// One basin index per future: entry r selects a basin of future r.
using BasinCombination = std::vector<int>;

/// Euclidean distance between two approximate profiles of the same horizon. Throws
/// std::invalid_argument when their sizes differ.
double ProfileDistance(const Eigen::VectorXd& a, const Eigen::VectorXd& b);

/// The paired combinations. profiles_per_future[r][b] is the approximate profile of basin b of
/// future r. For every future r taken as the reference (in index order) and every basin b of
/// r, each other future contributes its basin closest to b's profile (ties: lowest index).
/// Duplicates are dropped, keeping the first seen, so the result holds at most Σ_r c_r
/// combinations. A future with no basin, or no future at all, gives an empty result.
/// Throws std::invalid_argument when profiles differ in size.
std::vector<BasinCombination> PairClosestBasins(
    const std::vector<std::vector<Eigen::VectorXd>>& profiles_per_future);

/// The exhaustive mode: every combination of one basin per future (Π_r c_r of them) in
/// lexicographic order (future 0 most significant), stopping after cap combinations. When
/// truncated is not null it is set to whether combinations were left out. A future with no
/// basin, or no future at all, gives an empty, untruncated result. Throws
/// std::invalid_argument when a count is negative.
std::vector<BasinCombination> AllBasinCombinations(const std::vector<int>& basins_per_future,
                                                   size_t cap, bool* truncated);

}  // namespace ddp::planner
