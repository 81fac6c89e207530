#include "twin/render/camera_rig.h"

#include <gtest/gtest.h>

#include <array>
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

// --- framing (issue 22) ---

bool InFrame(const CameraRig& rig, double x, double y, double z, const CameraParams& p) {
  const auto px = ProjectPoint(rig.View(), p.fovy_deg, 640, 480, {x, y, z});
  return px && (*px)[0] >= 0.0 && (*px)[0] <= 640.0 && (*px)[1] >= 0.0 && (*px)[1] <= 480.0;
}

TEST(ProjectPointTest, TheLookatIsTheCentreAndLeftIsLeft) {
  const CameraView v{{1.0, 2.0, 0.0}, 3.0, 30.0, -20.0};
  const auto c = ProjectPoint(v, 45.0, 640, 480, v.lookat);
  ASSERT_TRUE(c);
  EXPECT_NEAR((*c)[0], 320.0, 1e-9);
  EXPECT_NEAR((*c)[1], 240.0, 1e-9);
  // a point to the camera's left (azimuth + 90°) is left of centre; one above it is higher
  const double az = 30.0 * M_PI / 180.0;
  const auto left =
      ProjectPoint(v, 45.0, 640, 480, {1.0 - 0.5 * std::sin(az), 2.0 + 0.5 * std::cos(az), 0.0});
  const auto up = ProjectPoint(v, 45.0, 640, 480, {1.0, 2.0, 0.5});
  ASSERT_TRUE(left && up);
  EXPECT_LT((*left)[0], 320.0);
  EXPECT_LT((*up)[1], 240.0);
  // behind the camera: nothing
  EXPECT_FALSE(
      ProjectPoint(v, 45.0, 640, 480, {1.0 - 10.0 * std::cos(az), 2.0 - 10.0 * std::sin(az), 0.0}));
}

TEST(CameraRigFramingTest, AChaseFocusBesideOrBehindTheCarComesIntoTheFrame) {
  const CameraParams p;
  for (const auto& focus : {std::array<double, 2>{3.0, 2.5}, std::array<double, 2>{-2.0, 1.0},
                            std::array<double, 2>{6.0, -1.5}}) {
    CameraRig rig(CameraMode::kChase, p);
    rig.Update(0.0, 0.0, 0.05, 0.0, 0.0);
    // without a focus the agent is outside the default view (the test means something)
    if (focus[0] < 0.0) {
      EXPECT_FALSE(InFrame(rig, focus[0], focus[1], 0.1, p));
    }
    for (int k = 1; k <= 60; ++k) rig.Update(0.0, 0.0, 0.05, 0.0, 0.033 * k, focus);
    EXPECT_TRUE(InFrame(rig, focus[0], focus[1], 0.1, p)) << focus[0] << "," << focus[1];
    EXPECT_TRUE(InFrame(rig, 0.0, 0.0, 0.05, p)) << "the car left the frame";
  }
}

TEST(CameraRigFramingTest, TheFocusFilterIsSmoothAndIndependentOfTheFrameRate) {
  const CameraParams p;
  CameraRig coarse(CameraMode::kChase, p), fine(CameraMode::kChase, p);
  coarse.Update(0, 0, 0, 0.0, 0.0);
  fine.Update(0, 0, 0, 0.0, 0.0);
  const std::array<double, 2> focus = {2.0, 2.0};
  coarse.Update(0, 0, 0, 0.0, 0.3, focus);
  for (int k = 1; k <= 30; ++k) fine.Update(0, 0, 0, 0.0, 0.01 * k, focus);
  EXPECT_NEAR(coarse.View().lookat[0], fine.View().lookat[0], 1e-9);
  EXPECT_NEAR(coarse.View().distance, fine.View().distance, 1e-9);
  // critically damped: moving toward the target without passing it
  CameraRig rig(CameraMode::kChase, p);
  rig.Update(0, 0, 0, 0.0, 0.0);
  double last = rig.View().lookat[1];
  for (int k = 1; k <= 100; ++k) {
    rig.Update(0, 0, 0, 0.0, 0.02 * k, focus);
    const double y = rig.View().lookat[1];
    EXPECT_GE(y, last - 1e-12);
    EXPECT_LE(y, 1.0 + 1e-9);  // halfway between the car's side and the focus
    last = y;
  }
  // the focus goes: the view goes back to the plain chase view
  for (int k = 1; k <= 200; ++k) rig.Update(0, 0, 0, 0.0, 2.0 + 0.02 * k);
  EXPECT_NEAR(rig.View().lookat[1], 0.0, 1e-4);
  EXPECT_NEAR(rig.View().distance, p.chase_distance, 1e-4);
}

TEST(CameraRigFramingTest, TheTopCameraFramesItsAreaFromTheFirstFrame) {
  CameraParams p;
  p.top_area = std::array<double, 4>{-2.0, -3.0, 18.0, 4.0};
  CameraRig rig(CameraMode::kTop, p);
  rig.Update(0.0, -0.3, 0.05, 0.0, 0.0);
  for (const double x : {-2.0, 18.0}) {
    for (const double y : {-3.0, 4.0}) EXPECT_TRUE(InFrame(rig, x, y, 0.0, p)) << x << "," << y;
  }
  // it stays put while the car drives
  const CameraView first = rig.View();
  rig.Update(10.0, -0.3, 0.05, 0.3, 5.0);
  EXPECT_EQ(rig.View().lookat, first.lookat);
  EXPECT_EQ(rig.View().azimuth_deg, first.azimuth_deg);
}

}  // namespace
}  // namespace ddp::twin::render
