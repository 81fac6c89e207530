// OverlayBuilder (twin/clip/overlay_builder.cc): the overlays of a frame come from the stack's typed
// plan and obstacles. No GL: only the OverlayFrame data is checked.

#include "twin/clip/overlay_builder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "tests/twin/crossing_scenario.h"
#include "tests/twin/mujoco_test_fixture.h"
#include "twin/episode/episode.h"
#include "twin/scenario/scenario.h"
#include "twin/world/world_xml.h"

namespace ddp::twin {
namespace {

class OverlayBuilderTest : public testing::MujocoTest {};

TEST_F(OverlayBuilderTest, FillsPathsStInsetHudAndSpeedFromThePlan) {
  const Scenario sc = ParseScenario(testing::CrossingScenarioYaml("overlay", "1.0", "walks_on"),
                                    "test.yaml", Models());
  OverlayBuilder builder({"overlay", "multi", "ped=walks_on"});
  EpisodeOptions opt;
  int ticks = 0;
  // what the last tick's overlay must show, read from the same stack
  size_t futures = 0, branches = 0, hypotheses = 0;
  double t_d = -1.0, last_s = 0.0;
  int followed = -1, likely = -1;
  opt.on_stack = [&](const planner::AutonomyStack& stack, double t) {
    builder.OnStack(stack, t);
    ++ticks;
    const planner::StackWatch& w = stack.watch();
    futures = w.problem.futures.size();
    branches = w.plan.branches.size();
    hypotheses = stack.config().agents[0].hypotheses.size();
    t_d = w.plan.decision_step * stack.horizon().dt;
    last_s = w.plan.branches[w.followed_branch].trajectory.s[w.plan.decision_step];
    followed = w.followed_branch;
    const std::vector<double>& p = stack.beliefs()[0].probabilities();
    likely = p[1] > p[0] ? 1 : 0;
  };
  RunEpisode(sc, Models(), opt);
  const render::OverlayFrame& f = builder.frame();

  EXPECT_EQ(f.hud.scenario, "overlay");
  EXPECT_EQ(f.hud.planner, "multi");
  EXPECT_EQ(f.hud.truth, "ped=walks_on");
  EXPECT_EQ(f.hud.status, "ok");
  EXPECT_EQ(f.hud.status_level, render::StatusLevel::kOk);
  ASSERT_TRUE(f.hud.decision_time_s.has_value());
  EXPECT_DOUBLE_EQ(*f.hud.decision_time_s, t_d);
  // the speed trace gets one sample per tick
  EXPECT_EQ(static_cast<int>(f.speed.t.size()), ticks);
  EXPECT_EQ(f.speed.v_max, 1.6);

  // one predicted path per hypothesis, the ego's branches, and its trunk
  ASSERT_EQ(hypotheses, 2u);
  EXPECT_EQ(f.paths.size(), hypotheses + branches + 1);
  for (const render::Polyline& p : f.paths) EXPECT_GE(p.xy.size(), 1u);
  // the trunk ends where the branches start, on the ego path (y = -0.3)
  const render::Polyline& trunk = f.paths.back();
  ASSERT_FALSE(trunk.xy.empty());
  EXPECT_NEAR(trunk.xy.back()[0], 0.9 + last_s, 1e-9);
  EXPECT_NEAR(trunk.xy.back()[1], -0.3, 1e-9);

  // ST inset: every future, every branch, the trunk up to t_d
  EXPECT_EQ(f.st.futures.size(), futures);
  EXPECT_EQ(f.st.branches.size(), branches);
  ASSERT_FALSE(f.st.trunk.t.empty());
  EXPECT_NEAR(f.st.trunk.t.back(), t_d, 1e-12);
  ASSERT_TRUE(f.st.decision_time_s.has_value());
  EXPECT_GT(f.st.horizon_s, 0.0);
  bool any_obstacle = false;
  for (const render::StFuture& fu : f.st.futures) any_obstacle |= !fu.obstacles.empty();
  EXPECT_TRUE(any_obstacle) << "the crossing future puts the pedestrian on the path";

  // the legend marks the followed future; the agent's body wears the colour of its most
  // likely hypothesis, the colour of that hypothesis' predicted path
  ASSERT_TRUE(f.hud.followed_future.has_value());
  EXPECT_EQ(*f.hud.followed_future, followed);
  ASSERT_EQ(f.tints.size(), 1u);
  EXPECT_EQ(f.tints[0].body, AgentBodyName(0));
  EXPECT_EQ(f.tints[0].group, kAgentPaintGroup);
  const render::Rgba body = f.tints[0].colour, path = FutureColour(likely);
  EXPECT_EQ(body.r, path.r);
  EXPECT_EQ(body.g, path.g);
  EXPECT_EQ(body.b, path.b);
}

TEST(OverlayBuilderColours, FuturesHaveDistinctColours) {
  const render::Rgba a = FutureColour(0), b = FutureColour(1);
  EXPECT_FALSE(a.r == b.r && a.g == b.g && a.b == b.b);
}

}  // namespace
}  // namespace ddp::twin
