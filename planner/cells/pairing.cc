#include "planner/cells/pairing.h"

#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace ddp::planner {

double ProfileDistance(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  if (a.size() != b.size()) {
    throw std::invalid_argument("profiles differ in size (" + std::to_string(a.size()) + " vs " +
                                std::to_string(b.size()) + ")");
  }
  return (a - b).norm();
}

std::vector<BasinCombination> PairClosestBasins(
    const std::vector<std::vector<Eigen::VectorXd>>& profiles_per_future) {
  const size_t m = profiles_per_future.size();
  std::vector<BasinCombination> out;
  if (m == 0) return out;
  for (const auto& basins : profiles_per_future) {
    if (basins.empty()) return out;  // that future has no feasible corridor: no problem at all
  }
  std::set<BasinCombination> seen;
  for (size_t r = 0; r < m; ++r) {
    for (size_t b = 0; b < profiles_per_future[r].size(); ++b) {
      const Eigen::VectorXd& ref = profiles_per_future[r][b];
      BasinCombination combo(m);
      combo[r] = static_cast<int>(b);
      for (size_t f = 0; f < m; ++f) {
        if (f == r) continue;
        // closest basin by Euclidean distance of the approximate profiles (appendix)
        int best = 0;
        double best_d = ProfileDistance(ref, profiles_per_future[f][0]);
        for (size_t c = 1; c < profiles_per_future[f].size(); ++c) {
          const double d = ProfileDistance(ref, profiles_per_future[f][c]);
          if (d < best_d) {  // strict: ties keep the lowest index
            best_d = d;
            best = static_cast<int>(c);
          }
        }
        combo[f] = best;
      }
      if (seen.insert(combo).second) out.push_back(std::move(combo));
    }
  }
  return out;
}

std::vector<BasinCombination> AllBasinCombinations(const std::vector<int>& basins_per_future,
                                                   size_t cap, bool* truncated) {
  if (truncated != nullptr) *truncated = false;
  std::vector<BasinCombination> out;
  for (size_t r = 0; r < basins_per_future.size(); ++r) {
    if (basins_per_future[r] < 0) {
      throw std::invalid_argument("basins_per_future[" + std::to_string(r) + "] is negative");
    }
  }
  if (basins_per_future.empty()) return out;
  for (int c : basins_per_future) {
    if (c == 0) return out;
  }
  // odometer over the counts, last future fastest (lexicographic order)
  BasinCombination combo(basins_per_future.size(), 0);
  while (true) {
    if (out.size() == cap) {
      if (truncated != nullptr) *truncated = true;
      return out;
    }
    out.push_back(combo);
    size_t r = combo.size();
    while (r > 0) {
      --r;
      if (++combo[r] < basins_per_future[r]) break;
      combo[r] = 0;
      if (r == 0) return out;  // wrapped around: every combination emitted
    }
  }
}

}  // namespace ddp::planner
