// Per-solve time of the multi-future QP backends on the same fixed, realistic problems:
// one future with a free road, the others with a pedestrian crossing ahead at different
// times, trunk up to N/4. Names: qp/<backend>/m<M>/N<N>. The reported time is the mean
// per solve; the counters median_us and p99_us are percentiles of per-solve wall times.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "planner/qp/multi_future_qp.h"
#include "planner/qp/qp_registry.h"
#include "planner/qp/tree_ipm/tree_ipm_qp_solver.h"

namespace ddp::planner {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

MultiFutureQp CrossingProblem(int m, int n) {
  MultiFutureQp qp;
  qp.horizon.dt = 0.1;
  qp.horizon.steps = n;
  qp.initial = {0.0, 2.0, 0.0};
  qp.decision_step = n / 4;
  for (int i = 0; i < m; ++i) {
    QpBranch b;
    b.probability = i == 0 ? 0.5 : 0.5 / (m - 1);
    if (m == 1) b.probability = 1.0;
    b.lb = Eigen::VectorXd::Constant(n + 1, -kInf);
    b.ub = Eigen::VectorXd::Constant(n + 1, kInf);
    if (i > 0) {
      // future i: a pedestrian occupies s in [6 + i/2, 7 + i/2] from t0 to t0 + 1.5 s; the
      // ego yields (stays behind it), made monotone: the bound holds from the start
      const double t0 = 1.5 + 0.25 * i;
      const double s_lo = 6.0 + 0.5 * i;
      for (int k = 1; k <= n; ++k) {
        if (k * qp.horizon.dt <= t0 + 1.5) b.ub[k] = s_lo;
      }
    }
    qp.branches.push_back(b);
  }
  return qp;
}

void BM_Qp(benchmark::State& state, const std::string& backend, int m, int n) {
  const MultiFutureQp qp = CrossingProblem(m, n);
  std::unique_ptr<QpSolver> solver = MakeQpSolver(backend);
  // which per-bound variant the tree IPM runs on this CPU (tree_ipm_bounds.h)
  if (const auto* tree = dynamic_cast<const TreeIpmQpSolver*>(solver.get())) {
    state.SetLabel("bound passes: " + tree->bound_passes());
  }
  if (solver->Solve(qp).status != QpStatus::kOptimal) {
    state.SkipWithError("benchmark problem not solved to optimality");
    return;
  }
  std::vector<double> times_us;
  int iterations = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    QpSolution sol = solver->Solve(qp);
    const auto stop = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(sol);
    times_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    iterations = sol.iterations;
  }
  std::sort(times_us.begin(), times_us.end());
  const size_t count = times_us.size();
  state.counters["median_us"] = times_us[count / 2];
  state.counters["p99_us"] = times_us[std::min(count - 1, (count * 99) / 100)];
  state.counters["solver_iters"] = iterations;
}

// Registered by hand so the names are exactly qp/<backend>/m<M>/N<N>.
const bool kRegistered = [] {
#if DDPLAN_WITH_IPOPT
  const std::vector<const char*> backends = {"tree_ipm", "ipopt"};
#else
  const std::vector<const char*> backends = {"tree_ipm"};
#endif
  for (const char* backend : backends) {
    for (int n : {50, 100}) {
      for (int m : {1, 2, 4, 8}) {
        const std::string name =
            std::string("qp/") + backend + "/m" + std::to_string(m) + "/N" + std::to_string(n);
        benchmark::RegisterBenchmark(name.c_str(), BM_Qp, std::string(backend), m, n)
            ->Unit(benchmark::kMicrosecond);
      }
    }
  }
  return true;
}();

}  // namespace
}  // namespace ddp::planner
