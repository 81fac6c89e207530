#include "planner/cells/reachability.h"

#include <gtest/gtest.h>

#include <random>

namespace ddp::planner {
namespace {

// Random admissible trajectories (limits respected at every step) must stay in the envelope.
TEST(ReachabilityTest, EnvelopeContainsRandomAdmissibleTrajectories) {
  const Horizon h{0.1, 50};
  const Limits lim{3.0, -3.0, 2.0, -10.0, 10.0};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const EgoState x0{u(rng) * 5, u(rng) * 3, -2 + 3 * u(rng)};
    const ReachEnvelope env = ComputeReachEnvelope(h, x0, lim);
    double s = x0.s, v = x0.v, a = x0.a;
    for (int k = 0; k < h.steps; ++k) {
      // pick a random jerk, then repair it into the limits where possible
      double j = lim.j_min + (lim.j_max - lim.j_min) * u(rng);
      for (int tries = 0; tries < 20; ++tries) {
        const double a1 = a + j * h.dt, v1 = v + a * h.dt + j * h.dt * h.dt / 2;
        if (a1 >= lim.a_min && a1 <= lim.a_max && v1 >= 0 && v1 <= lim.v_max) break;
        j = lim.j_min + (lim.j_max - lim.j_min) * u(rng);
      }
      const double a1 = a + j * h.dt, v1 = v + a * h.dt + j * h.dt * h.dt / 2;
      if (!(a1 >= lim.a_min && a1 <= lim.a_max && v1 >= 0 && v1 <= lim.v_max)) break;
      s += v * h.dt + a * h.dt * h.dt / 2 + j * h.dt * h.dt * h.dt / 6;
      v = v1;
      a = a1;
      EXPECT_LE(s, env.s_max[k + 1] + 1e-9) << "trial " << trial << " step " << k + 1;
      EXPECT_GE(s, env.s_min[k + 1] - 1e-9) << "trial " << trial << " step " << k + 1;
    }
  }
}

// Found in review: at rest while still braking, the discrete constraints let the car roll back
// a little within a step (v_0 = 0, a_0 = −1, j = j_max: s_1 = −6.7 mm at dt = 0.2 s).
TEST(ReachabilityTest, LowerEdgeAllowsTheSubStepDip) {
  const Horizon h{0.2, 25};
  const Limits lim{3.0, -3.0, 2.0, -10.0, 10.0};
  const ReachEnvelope env = ComputeReachEnvelope(h, {0.0, 0.0, -1.0}, lim);
  const double s1 = 0.0 + 0.0 * h.dt - 1.0 * h.dt * h.dt / 2 + lim.j_max * h.dt * h.dt * h.dt / 6;
  EXPECT_LE(env.s_min[1], s1 + 1e-12);
  for (int k = 0; k <= h.steps; ++k) EXPECT_LE(env.s_min[k], env.s_max[k]);
}

TEST(ReachabilityTest, FullThrottleAndFullBrakeAreOnTheEnvelope) {
  const Horizon h{0.1, 30};
  const Limits lim{3.0, -3.0, 2.0, -10.0, 10.0};
  const ReachEnvelope env = ComputeReachEnvelope(h, {0.0, 1.0, 0.0}, lim);
  // braking from 1 m/s: v²/(2|a_min|) = 0.17 m plus the 0.3 s jerk ramp to a_min ≈ 0.3 m
  EXPECT_GT(env.s_min[h.steps], 0.17);
  EXPECT_LT(env.s_min[h.steps], 0.35);
  // accelerating: at most v_max for the remaining time
  EXPECT_LE(env.s_max[h.steps], 3.0 * 3.0);
  EXPECT_GT(env.s_max[h.steps], 1.0 * 3.0);
}

}  // namespace
}  // namespace ddp::planner
