#pragma once

/// @file
/// Multi-future QP instances shared by the QP backend tests: hand-made ones and a seeded
/// generator of corridors cut by obstacle-like rectangles.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "planner/qp/multi_future_qp.h"

namespace ddp::planner::testing {

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/// m branches of equal probability over N steps, every corridor unbounded.
inline MultiFutureQp FreeProblem(int m, int n, int d, double v0 = 1.0, double a0 = 0.0) {
  MultiFutureQp qp;
  qp.horizon.steps = n;
  qp.horizon.dt = 0.1;
  qp.initial = {0.0, v0, a0};
  qp.decision_step = d;
  for (int i = 0; i < m; ++i) {
    QpBranch b;
    b.probability = 1.0 / m;
    b.lb = Eigen::VectorXd::Constant(n + 1, -kInf);
    b.ub = Eigen::VectorXd::Constant(n + 1, kInf);
    qp.branches.push_back(b);
  }
  return qp;
}

/// A stop line: s ≤ stop at every step from `from` on.
inline void AddStop(QpBranch& b, int from, double stop) {
  for (int k = from; k < b.ub.size(); ++k) b.ub[k] = std::min(b.ub[k], stop);
}

/// A seeded random instance: m futures (m in {1,2,3,4,8}), N in 1..max_steps, random d,
/// random initial state (sometimes outside the limits), random weights, and corridors
/// from random obstacle rectangles, each passed before or after, made monotone.
/// Some instances are infeasible by construction (obstacles too close, overlapping sides).
inline MultiFutureQp RandomProblem(std::mt19937& rng, int max_steps = 60) {
  auto uniform = [&rng](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng);
  };
  auto pick = [&rng](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  static constexpr int kBranchCounts[] = {1, 2, 3, 4, 8};
  const int m = kBranchCounts[pick(0, 4)];
  const int n = pick(1, max_steps);
  MultiFutureQp qp;
  qp.horizon.steps = n;
  qp.horizon.dt = pick(0, 3) == 0 ? 0.2 : 0.1;
  qp.decision_step = pick(0, 3) == 0 ? (pick(0, 1) == 0 ? 0 : n) : pick(0, n);
  qp.limits.v_max = uniform(2.0, 4.0);
  qp.limits.a_min = -uniform(2.0, 4.0);
  qp.limits.a_max = uniform(1.0, 3.0);
  qp.limits.j_min = -uniform(5.0, 15.0);
  qp.limits.j_max = uniform(5.0, 15.0);
  qp.weights.v_ref = uniform(1.0, qp.limits.v_max + 0.5);
  qp.weights.w_v = uniform(0.5, 2.0);
  qp.weights.w_a = uniform(0.2, 2.0);
  qp.weights.w_j = uniform(0.02, 0.5);
  qp.weights.w_s = uniform(0.0, 0.5);
  qp.initial.s = uniform(-5.0, 5.0);
  qp.initial.v = uniform(0.0, qp.limits.v_max);
  qp.initial.a = uniform(-1.0, 1.0);
  switch (pick(0, 9)) {
    case 0:  // faster than allowed
      qp.initial.v = qp.limits.v_max + uniform(0.0, 0.15);
      break;
    case 1:  // braking harder than allowed
      qp.initial.a = qp.limits.a_min - uniform(0.0, 1.0);
      break;
    case 2:  // standing still
      qp.initial.v = 0.0;
      qp.initial.a = 0.0;
      break;
    default:
      break;
  }
  const double horizon_time = n * qp.horizon.dt;
  std::vector<double> weights(m);
  double total = 0.0;
  for (double& w : weights) total += (w = uniform(0.05, 1.0));
  for (int i = 0; i < m; ++i) {
    QpBranch b;
    b.probability = weights[i] / total;
    b.lb = Eigen::VectorXd::Constant(n + 1, pick(0, 2) == 0 ? qp.initial.s - 1.0 : -kInf);
    b.ub = Eigen::VectorXd::Constant(n + 1, kInf);
    const int obstacles = pick(0, 2);
    for (int o = 0; o < obstacles; ++o) {
      const double t0 = uniform(0.0, horizon_time);
      const double t1 = t0 + uniform(0.1, 2.0);
      const bool before = pick(0, 2) == 0;
      // placed around where coasting would be at t0, so both verdicts are common
      const double coast = qp.initial.s + qp.initial.v * t0;
      const double s_lo = before ? coast + uniform(-4.0, 1.0) : coast + uniform(-1.0, 6.0);
      const double s_hi = s_lo + uniform(0.2, 3.0);
      for (int k = 1; k <= n; ++k) {
        const double t = k * qp.horizon.dt;
        if (t < t0 || t > t1) continue;
        if (before) {
          b.lb[k] = std::max(b.lb[k], s_hi);
        } else {
          b.ub[k] = std::min(b.ub[k], s_lo);
        }
      }
    }
    if (pick(0, 4 * m) == 0) {  // a zero-width corridor at one step, near coasting
      const int k = pick(1, n);
      const double s = qp.initial.s + qp.initial.v * k * qp.horizon.dt + uniform(-0.3, 0.3);
      if (b.lb[k] <= s && s <= b.ub[k]) b.lb[k] = b.ub[k] = s;
    }
    // monotone: the car never reverses, so a lower bound holds later and an upper earlier
    for (int k = 2; k <= n; ++k) b.lb[k] = std::max(b.lb[k], b.lb[k - 1]);
    for (int k = n - 1; k >= 1; --k) b.ub[k] = std::min(b.ub[k], b.ub[k + 1]);
    qp.branches.push_back(b);
  }
  return qp;
}

}  // namespace ddp::planner::testing
