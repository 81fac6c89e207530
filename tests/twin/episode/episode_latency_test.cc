// Delay compensation in closed loop (README "Latency and the fail-safe stop"): the stack is
// told the car's calibrated latency; the emulated VESC is slower (0.15 s) or has none, and the
// run is as safe either way. Before the compensation, the shipped pedestrian scene under its
// unlikely truth collided at 0.1 s and at 0.15 s of latency (twin report --latency, seed 1).

#include <gtest/gtest.h>

#include "tests/twin/mujoco_test_fixture.h"
#include "twin/episode/episode.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {
namespace {

class EpisodeLatencyTest : public testing::MujocoTest {};

TEST_F(EpisodeLatencyTest, ALatencyRunIsAsSafeAsOneWithout) {
  Scenario sc = LoadScenario(Models() / "scenarios" / "pedestrian_may_cross.yaml", Models());
  OverrideTruth(sc, "ped", "crosses");
  EpisodeOptions opt;
  opt.planner = planner::PlannerKind::kMulti;
  opt.seed = 1;
  opt.vesc.actuation_latency = 0.0;
  const RunMetrics none = RunEpisode(sc, Models(), opt);
  opt.vesc.actuation_latency = 0.15;
  const RunMetrics late = RunEpisode(sc, Models(), opt);
  EXPECT_FALSE(none.collided);
  EXPECT_FALSE(late.collided) << "at " << late.first_collision_s.value_or(-1);
  EXPECT_GE(late.min_clearance_m, 0.1);  // the scenario's own expectation
  EXPECT_GE(late.min_clearance_m, none.min_clearance_m - 0.05);  // not less safe
  EXPECT_EQ(late.emergencies, 0);
}

}  // namespace
}  // namespace ddp::twin
