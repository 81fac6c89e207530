// The agent the camera keeps in view (twin/clip/conflict_focus.cc): BindingObstacle picks the
// obstacle of the followed branch's future with the least slack to its profile; and, run
// through every shipped scenario with the real camera rig, the binding agent at the closest
// approach projects inside the chase camera's 640×480 frame (ProjectPoint: no GL needed).

#include "twin/clip/conflict_focus.h"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "twin/episode/episode.h"
#include "twin/io/model_paths.h"
#include "twin/render/camera_rig.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {
namespace {

// a plan of one branch for future `future` driving s = k·0.1·v over 10 steps of 0.1 s
planner::Plan PlanAt(double v, const std::string& future = "f") {
  planner::Plan plan;
  plan.horizon.dt = 0.1;
  plan.horizon.steps = 10;
  planner::PlanBranch b;
  b.future = future;
  b.trajectory.s = Eigen::VectorXd::LinSpaced(11, 0.0, v);
  plan.branches.push_back(b);
  return plan;
}

planner::Future FutureOf(std::vector<planner::StObstacle> obstacles,
                         const std::string& name = "f") {
  return {name, 1.0, std::move(obstacles)};
}

TEST(BindingObstacle, TheLeastSlackOverTheHorizonBinds) {
  // the car reaches s = 1 at t = 1; "near" starts at s = 1.3 (slack 0.3), "far" at 2.0
  const planner::Plan plan = PlanAt(1.0);
  const std::vector<planner::Future> futures = {
      FutureOf({planner::StObstacle::Rectangle("far", 0.0, 1.0, 2.0, 3.0),
                planner::StObstacle::Rectangle("near", 0.5, 1.0, 1.3, 1.6)})};
  const std::optional<Binding> b = BindingObstacle(plan, 0, futures);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->agent, "near");
  EXPECT_NEAR(b->slack_m, 0.3, 1e-9);
}

TEST(BindingObstacle, PassingInFrontCountsTheDistanceAhead) {
  // an obstacle behind the car's profile (it passes first): slack s − s_hi
  const planner::Plan plan = PlanAt(2.0);
  const std::vector<planner::Future> futures = {
      FutureOf({planner::StObstacle::Rectangle("behind", 0.8, 1.0, 0.0, 1.5)})};
  const std::optional<Binding> b = BindingObstacle(plan, 0, futures);
  ASSERT_TRUE(b);
  EXPECT_NEAR(b->slack_m, 1.6 - 1.5, 1e-9);  // at t = 0.8 the car is at s = 1.6
}

TEST(BindingObstacle, AProfileInsideAnObstacleHasNegativeSlack) {
  const planner::Plan plan = PlanAt(1.0);
  const std::vector<planner::Future> futures = {
      FutureOf({planner::StObstacle::Rectangle("in", 0.0, 1.0, 0.4, 0.8)})};
  const std::optional<Binding> b = BindingObstacle(plan, 0, futures);
  ASSERT_TRUE(b);
  EXPECT_LT(b->slack_m, 0.0);
}

TEST(BindingObstacle, AnotherFuturesObstaclesCountOnTheTrunkOnly) {
  // branch 0 follows "b"; branch 1 plans for "a", whose obstacle is near the profile late
  planner::Plan plan = PlanAt(1.0, "b");
  plan.branches.push_back(plan.branches[0]);
  plan.branches[1].future = "a";
  const std::vector<planner::Future> futures = {
      FutureOf({planner::StObstacle::Rectangle("other", 0.8, 1.0, 1.1, 1.2)}, "a"),
      FutureOf({planner::StObstacle::Rectangle("mine", 0.0, 1.0, 3.0, 4.0)}, "b")};
  plan.decision_step = 2;  // decided at 0.2 s: "a" has no say after it
  EXPECT_EQ(BindingObstacle(plan, 0, futures)->agent, "mine");
  plan.decision_step = 10;  // undecided over the horizon: the trunk serves "a" too
  EXPECT_EQ(BindingObstacle(plan, 0, futures)->agent, "other");
  plan.branches[1].dropped = true;  // below the probability floor: not planned for
  EXPECT_EQ(BindingObstacle(plan, 0, futures)->agent, "mine");
}

TEST(BindingObstacle, OnlyTheFollowedBranchsFutureCountsAndNoneIsNothing) {
  planner::Plan plan = PlanAt(1.0, "b");
  const std::vector<planner::Future> futures = {
      FutureOf({planner::StObstacle::Rectangle("other", 0.0, 1.0, 1.1, 1.2)}, "a"),
      FutureOf({planner::StObstacle::Rectangle("mine", 0.0, 1.0, 3.0, 4.0)}, "b")};
  EXPECT_EQ(BindingObstacle(plan, 0, futures)->agent, "mine");
  // an obstacle outside the horizon never blocks a step: nothing binds
  const std::vector<planner::Future> late = {
      FutureOf({planner::StObstacle::Rectangle("late", 5.0, 6.0, 0.0, 1.0)}, "b")};
  EXPECT_FALSE(BindingObstacle(plan, 0, late));
  EXPECT_FALSE(BindingObstacle(plan, 0, {FutureOf({}, "b")}));
  EXPECT_FALSE(BindingObstacle(plan, 3, futures));  // no such branch
  plan.branches.clear();
  EXPECT_FALSE(BindingObstacle(plan, 0, futures));
}

// What the chase camera sees at the closest approach of one run.
struct ClosestApproach {
  double clearance = std::numeric_limits<double>::infinity();
  double t = 0.0;
  std::string agent;  // the binding agent then; empty: none
  bool in_frame = false;
};

// Runs the scenario as a clip would (ConflictFocus → the rig's focus, updated every physics
// step with the followed body's pose) and projects the binding agent at the closest approach.
ClosestApproach RunAndFrame(const Scenario& sc) {
  render::CameraParams params;  // 45° field of view, 4:3: a 640×480 clip of the shipped model
  render::CameraRig rig(render::CameraMode::kChase, params);
  ConflictFocus focus;
  ClosestApproach at;
  EpisodeOptions opt;
  opt.on_stack = [&](const planner::AutonomyStack& stack, double) { focus.OnStack(stack); };
  opt.on_step = [&](const World& world, double t) {
    const int car = mj_name2id(&world.model(), mjOBJ_BODY, "car");
    const mjtNum* p = world.data().xpos + 3 * car;
    const mjtNum* r = world.data().xmat + 9 * car;
    const std::optional<std::array<double, 2>> f = focus.Focus(world);
    rig.Update(p[0], p[1], p[2], std::atan2(r[3], r[0]), t, f);
    double clearance = std::numeric_limits<double>::infinity();
    for (int i = 0; i < world.agent_count(); ++i)
      clearance = std::min(clearance, world.Clearance(i));
    if (clearance >= at.clearance) return;
    at = {clearance, t, f ? focus.agent() : std::string(), false};
    if (!f) return;
    const auto px =
        render::ProjectPoint(rig.View(), params.fovy_deg, 640, 480, {(*f)[0], (*f)[1], 0.05});
    at.in_frame =
        px && (*px)[0] >= 0.0 && (*px)[0] <= 640.0 && (*px)[1] >= 0.0 && (*px)[1] <= 480.0;
  };
  RunEpisode(sc, ModelsDir(), opt);
  return at;
}

TEST(ConflictFramingTest, AtTheClosestApproachOfEveryShippedScenarioTheBindingAgentIsInFrame) {
  int scenarios = 0;
  for (const auto& e : std::filesystem::directory_iterator(ModelsDir() / "scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    ++scenarios;
    const Scenario sc = LoadScenario(e.path(), ModelsDir());
    const ClosestApproach at = RunAndFrame(sc);
    EXPECT_FALSE(at.agent.empty()) << sc.name << ": no focus at the closest approach (t = " << at.t
                                   << ", clearance " << at.clearance << " s)";
    EXPECT_TRUE(at.in_frame) << sc.name << ": " << at.agent << " outside the frame at t = " << at.t
                             << " s";
  }
  EXPECT_GE(scenarios, 4);
}

}  // namespace
}  // namespace ddp::twin
