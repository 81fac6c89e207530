#include "planner/qp/tree_ipm/tree_ipm_bounds.h"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "planner/qp/tree_ipm/tree_ipm_qp_solver.h"
#include "tests/planner/qp_test_problems.h"
#include "tests/skip_or_fail.h"

namespace ddp::planner::tree_ipm {
namespace {

bool CpuHasAvx512() {
#if defined(__x86_64__) && defined(__GNUC__)
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx512f");
#else
  return false;
#endif
}

TEST(TreeIpmBounds, SelectsTheWidestVariantAllowed) {
  const BoundPasses baseline = SelectBoundPasses(2);
  EXPECT_EQ(baseline.name, "baseline");
  EXPECT_EQ(baseline.lanes, 2);
  const BoundPasses best = SelectBoundPasses(8);
  EXPECT_EQ(best.name, CpuHasAvx512() ? "avx512f" : "baseline");
  EXPECT_NE(best.residual, nullptr);
  EXPECT_NE(best.corrector, nullptr);
  EXPECT_NE(best.recover, nullptr);
}

// Random but valid bound states: positive slacks and duals, some bounds unused.
std::vector<NodeBounds> RandomNodes(std::mt19937& rng, int count) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<NodeBounds> nodes(count);
  for (NodeBounds& nb : nodes) {
    for (int g = 0; g < 8; ++g) {
      const bool used = u(rng) < 0.8;
      nb.mask[g] = used ? 1.0 : 0.0;
      nb.sign[g] = used ? (g < 4 ? 1.0 : -1.0) : 0.0;
      nb.bound[g] = used ? 10 * u(rng) - 5 : 0.0;
      nb.w[g] = used ? std::exp(10 * u(rng) - 8) : 1.0;
      nb.z[g] = used ? std::exp(10 * u(rng) - 5) : 1.0;
      nb.e[g] = used ? std::exp(10 * u(rng) - 8) : 1.0;
      nb.f[g] = used ? std::exp(10 * u(rng) - 5) : 1.0;
      nb.dw[g] = used ? u(rng) - 0.5 : 0.0;
      nb.dz[g] = used ? u(rng) - 0.5 : 0.0;
      nb.de[g] = used ? u(rng) - 0.5 : 0.0;
      nb.df[g] = used ? u(rng) - 0.5 : 0.0;
      nb.cwz[g] = u(rng) - 0.5;
      nb.cef[g] = u(rng) - 0.5;
    }
    for (int c = 0; c < 4; ++c) {
      nb.cost_diag[c] = u(rng);
      nb.cost_lin[c] = u(rng) - 0.5;
      nb.y[c] = 10 * u(rng) - 5;
      nb.dy[c] = u(rng) - 0.5;
    }
  }
  return nodes;
}

bool SameBytes(const std::vector<NodeBounds>& a, const std::vector<NodeBounds>& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), a.size() * sizeof(NodeBounds)) == 0;
}

// The property the dispatch rests on: each pass of the wide variant writes exactly the
// bytes the baseline writes, and returns exactly its sums.
TEST(TreeIpmBounds, VariantsWriteIdenticalBits) {
  if (!CpuHasAvx512()) DDPLAN_SKIP_OR_FAIL() << "this CPU runs only the baseline variant";
  const BoundPasses wide = SelectBoundPasses(8), base = SelectBoundPasses(2);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int count = 1 + trial * 7;
    std::vector<NodeBounds> a = RandomNodes(rng, count), b = a;
    const BoundSums sa = wide.residual(a.data(), count, 0.37, 1e6);
    const BoundSums sb = base.residual(b.data(), count, 0.37, 1e6);
    EXPECT_EQ(sa.comp, sb.comp);
    EXPECT_EQ(sa.primal, sb.primal);
    EXPECT_EQ(sa.scale, sb.scale);
    ASSERT_TRUE(SameBytes(a, b)) << "residual pass, trial " << trial;
    const StepSums pa = wide.recover(a.data(), count, false, 0.0, 0.0);
    const StepSums pb = base.recover(b.data(), count, false, 0.0, 0.0);
    EXPECT_EQ(pa.ratio, pb.ratio);
    EXPECT_EQ(pa.c2, pb.c2);
    ASSERT_TRUE(SameBytes(a, b)) << "predictor recovery, trial " << trial;
    wide.corrector(a.data(), count, 0.8, 1e-3);
    base.corrector(b.data(), count, 0.8, 1e-3);
    ASSERT_TRUE(SameBytes(a, b)) << "corrector pass, trial " << trial;
    const StepSums ca = wide.recover(a.data(), count, true, 0.8, 1e-3);
    const StepSums cb = base.recover(b.data(), count, true, 0.8, 1e-3);
    EXPECT_EQ(ca.ratio, cb.ratio);
    ASSERT_TRUE(SameBytes(a, b)) << "corrector recovery, trial " << trial;
  }
}

// And so whole solves: the same verdict, iterations, cost and trajectories to the bit.
TEST(TreeIpmBounds, SolvesAreIdenticalAcrossVariants) {
  if (!CpuHasAvx512()) DDPLAN_SKIP_OR_FAIL() << "this CPU runs only the baseline variant";
  TreeIpmOptions narrow;
  narrow.max_vector_lanes = 2;
  TreeIpmQpSolver wide_solver, base_solver(narrow);
  ASSERT_EQ(wide_solver.bound_passes(), "avx512f");
  ASSERT_EQ(base_solver.bound_passes(), "baseline");
  std::mt19937 rng(99);
  for (int t = 0; t < 100; ++t) {
    const MultiFutureQp qp = testing::RandomProblem(rng);
    const QpSolution a = wide_solver.Solve(qp), b = base_solver.Solve(qp);
    ASSERT_EQ(a.status, b.status) << t;
    ASSERT_EQ(a.iterations, b.iterations) << t;
    ASSERT_EQ(a.cost, b.cost) << t;
    ASSERT_EQ(a.branches.size(), b.branches.size()) << t;
    for (size_t i = 0; i < a.branches.size(); ++i) {
      EXPECT_EQ(a.branches[i].s, b.branches[i].s) << t;
      EXPECT_EQ(a.branches[i].v, b.branches[i].v) << t;
      EXPECT_EQ(a.branches[i].a, b.branches[i].a) << t;
      EXPECT_EQ(a.branches[i].j, b.branches[i].j) << t;
    }
  }
}

}  // namespace
}  // namespace ddp::planner::tree_ipm
