// Algorithm 1 (approximate profile from bounds) on one basin's monotone bounds.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <random>

#include "planner/cells/approx_profile.h"

namespace ddp::planner {
namespace {

struct Bounds {
  Eigen::VectorXd lb, ub;
};

// A basin of a realistic scene at dt = 0.1 s: the ego (s = 0, v = 1.5 m/s, v_max 3, a_max 2,
// a_min −3) stays behind a lead car, yields to a pedestrian crossing at 5–6 m and passes in
// front of a crossing car at 1–1.6 m; at T100 a second pedestrian further on is yielded to.
Bounds SceneBounds(int n) {
  const double dt = 0.1, v0 = 1.5;
  Bounds b{Eigen::VectorXd(n + 1), Eigen::VectorXd(n + 1)};
  for (int k = 0; k <= n; ++k) {
    const double t = k * dt;
    const double t_acc = std::min(t, (3.0 - v0) / 2.0);  // accelerate to v_max, then cruise
    const double reach = v0 * t_acc + t_acc * t_acc + 3.0 * (t - t_acc);
    const double t_brk = std::min(t, v0 / 3.0);  // brake to a stop
    const double stop = v0 * t_brk - 1.5 * t_brk * t_brk;
    double ub = std::min(reach, 4.0 + 1.2 * t - 1.0);             // lead car's rear minus a gap
    if (t <= 3.5) ub = std::min(ub, 5.0);                         // pedestrian 1, yielded to
    if (n > 50 && t >= 6.0 && t <= 8.0) ub = std::min(ub, 11.0);  // pedestrian 2
    double lb = stop;
    if (t >= 1.0) lb = std::max(lb, 1.6);  // crossing car, passed in front
    b.lb[k] = lb;
    b.ub[k] = ub;
  }
  // monotone pre-processing (the car does not reverse)
  for (int k = n - 1; k >= 0; --k) b.ub[k] = std::min(b.ub[k], b.ub[k + 1]);
  for (int k = 1; k <= n; ++k) b.lb[k] = std::max(b.lb[k], b.lb[k - 1]);
  return b;
}

// Interleaved lower and upper stairs with a narrow pass: the appendix's O(T²) worst case.
Bounds StaircaseBounds(int n) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> tread(1, 3);
  std::uniform_real_distribution<double> rise(0.5, 2.0);
  Bounds b{Eigen::VectorXd(n + 1), Eigen::VectorXd(n + 1)};
  double level = 0.0;
  for (int k = 0; k <= n;) {
    const int len = tread(rng);
    const double r = rise(rng);
    for (int j = 0; j < len && k <= n; ++j, ++k) {
      b.lb[k] = level;
      b.ub[k] = level + r + 0.05;
    }
    level += r;
  }
  return b;
}

void Run(benchmark::State& state, const Bounds& b) {
  for (auto _ : state) {
    auto p = ApproximateProfile(b.lb, b.ub, 0.0);
    benchmark::DoNotOptimize(p);
  }
}

template <int N>
void BM_Scene(benchmark::State& state) {
  Run(state, SceneBounds(N));
}
template <int N>
void BM_Staircase(benchmark::State& state) {
  Run(state, StaircaseBounds(N));
}

BENCHMARK(BM_Scene<50>)->Name("approx_profile/T50");
BENCHMARK(BM_Scene<100>)->Name("approx_profile/T100");
BENCHMARK(BM_Staircase<100>)->Name("approx_profile/staircase/T100");

}  // namespace
}  // namespace ddp::planner
