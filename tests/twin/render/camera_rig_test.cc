#include "twin/render/camera_rig.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ddp::twin::render {
namespace {

mjvCamera Apply(const CameraRig& rig) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  rig.Apply(&cam);
  return cam;
}

TEST(CameraRigTest, ChaseLooksAlongTheHeadingFromBehind) {
  CameraRig rig(CameraMode::kChase);
  rig.Update(1.0, 2.0, 0.05, 0.5, 0.0);
  const mjvCamera cam = Apply(rig);
  EXPECT_EQ(cam.type, mjCAMERA_FREE);
  EXPECT_NEAR(cam.azimuth, 0.5 * 180.0 / M_PI, 1e-9);  // first update snaps
  EXPECT_LT(cam.elevation, 0.0);
  const CameraParams p;
  EXPECT_NEAR(cam.lookat[0], 1.0 + p.chase_lead * std::cos(0.5), 1e-12);
  EXPECT_NEAR(cam.lookat[1], 2.0 + p.chase_lead * std::sin(0.5), 1e-12);
}

TEST(CameraRigTest, HeadingFollowsWithItsTimeConstantOfSimTime) {
  CameraParams p;
  p.heading_time_constant_s = 0.5;
  // the same sim-time span in one step or in many: the same heading
  CameraRig coarse(CameraMode::kTop, p), fine(CameraMode::kTop, p);
  coarse.Update(0, 0, 0, 0.0, 0.0);
  fine.Update(0, 0, 0, 0.0, 0.0);
  coarse.Update(0, 0, 0, 1.0, 0.5);
  for (int k = 1; k <= 50; ++k) fine.Update(0, 0, 0, 1.0, 0.01 * k);
  const double expected = (1.0 - std::exp(-1.0)) * 180.0 / M_PI;
  EXPECT_NEAR(Apply(coarse).azimuth, expected, 1e-9);
  EXPECT_NEAR(Apply(fine).azimuth, expected, 1e-9);
  // going back in time (a new run) snaps
  coarse.Update(0, 0, 0, -1.0, 0.0);
  EXPECT_NEAR(Apply(coarse).azimuth, -180.0 / M_PI, 1e-9);
}

TEST(CameraRigTest, SameSequenceSameCamera) {
  CameraRig a(CameraMode::kSide), b(CameraMode::kSide);
  for (int k = 0; k < 100; ++k) {
    const double t = 0.033 * k, yaw = std::sin(t);
    a.Update(t, 0.1 * t, 0.05, yaw, t);
    b.Update(t, 0.1 * t, 0.05, yaw, t);
  }
  const mjvCamera ca = Apply(a), cb = Apply(b);
  EXPECT_EQ(ca.azimuth, cb.azimuth);
  EXPECT_EQ(ca.lookat[0], cb.lookat[0]);
  EXPECT_EQ(ca.lookat[1], cb.lookat[1]);
}

TEST(CameraRigTest, HeadingWrapsTheShortWay) {
  CameraRig rig(CameraMode::kChase);
  rig.Update(0, 0, 0, 3.1, 0.0);
  rig.Update(0, 0, 0, -3.1, 10.0);  // 0.08 rad further, across ±π
  EXPECT_NEAR(std::abs(Apply(rig).azimuth), 3.1 * 180.0 / M_PI + 0.0, 5.0);
}

}  // namespace
}  // namespace ddp::twin::render
