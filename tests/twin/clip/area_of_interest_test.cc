// The top camera's area (twin/clip/area_of_interest.cc): it holds the ego path to the goal
// and every agent's motion under every future over the run, with its margin.

#include "twin/clip/area_of_interest.h"

#include <gtest/gtest.h>

#include "tests/twin/crossing_scenario.h"
#include "twin/io/model_paths.h"

namespace ddp::twin {
namespace {

TEST(AreaOfInterest, HoldsTheEgoPathAndEveryFutureWithItsMargin) {
  const Scenario sc =
      ParseScenario(testing::CrossingScenarioYaml("aoi", "4.0", "walks_on"), "t.yaml", ModelsDir());
  const std::array<double, 4> box = AreaOfInterest(sc, 0.5);
  // ego: x from 0.9 to 0.9 + goal 7.1 = 8.0 at y = -0.3; the pedestrian: walking on to
  // x = 3 + 4 s · 1 m/s = 7, or crossing down to y = 0.75 - 2 = -1.25 by t = 4 s
  EXPECT_NEAR(box[0], 0.9 - 0.5, 1e-9);
  EXPECT_NEAR(box[2], 8.0 + 0.5, 1e-9);
  EXPECT_NEAR(box[3], 0.75 + 0.5, 1e-9);
  EXPECT_NEAR(box[1], -1.25 - 0.5, 0.05);
}

TEST(AreaOfInterest, FrameScenarioSetsTheTopCamerasArea) {
  const Scenario sc =
      ParseScenario(testing::CrossingScenarioYaml("aoi", "4.0", "walks_on"), "t.yaml", ModelsDir());
  render::ClipOptions o;
  EXPECT_FALSE(o.render.camera_params.top_area);
  FrameScenario(sc, &o);
  ASSERT_TRUE(o.render.camera_params.top_area);
  EXPECT_EQ(*o.render.camera_params.top_area, AreaOfInterest(sc));
}

}  // namespace
}  // namespace ddp::twin
