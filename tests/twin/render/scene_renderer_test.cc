#include "twin/render/scene_renderer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>

#include "gl_test_support.h"
#include "image_probe.h"
#include "render_test_world.h"
#include "twin/render/hud.h"

namespace ddp::twin::render {
namespace {

// the ego (chassis rgba 0.15 0.35 0.8, cabin and roof disc in blues) over road: blue, and
// darker than the sky
bool IsCarColour(const std::uint8_t* p) {
  return p[2] > p[0] + 50 && p[2] > p[1] + 25 && p[0] < 110;
}

// the share of car-coloured pixels in the (2r+1)² square around (x, y)
double CarShare(const Image& image, double x, double y, int r = 3) {
  int hits = 0, n = 0;
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const int px = static_cast<int>(x) + dx, py = static_cast<int>(y) + dy;
      if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
      hits += IsCarColour(image.At(px, py));
      ++n;
    }
  }
  return n > 0 ? static_cast<double>(hits) / n : 0.0;
}

std::array<double, 3> ChassisCentre(const World& world) {
  const int g = mj_name2id(&world.model(), mjOBJ_GEOM, "chassis");
  const mjtNum* p = world.data().geom_xpos + 3 * g;
  return {p[0], p[1], p[2]};
}

class SceneRendererTest : public ::testing::Test {
 protected:
  void SetUp() override { world_ = testing::MakeTestWorld(); }
  std::unique_ptr<World> world_;
};

TEST_F(SceneRendererTest, FrameHasTheRequestedSizeAndIsNotBlank) {
  DDPLAN_REQUIRE_EGL(gl);
  for (const FrameSize size : {FrameSize{640, 480}, FrameSize{320, 240}, FrameSize{1280, 720}}) {
    RenderOptions options;
    options.size = size;
    SceneRenderer renderer(*gl, world_->model(), options);
    const Image& image = renderer.Render(world_->data(), world_->time());
    ASSERT_EQ(image.width, size.width);
    ASSERT_EQ(image.height, size.height);
    ASSERT_EQ(image.rgb.size(), 3u * size.width * size.height);
    // pixel statistics: many colours, real contrast, no colour covering most of the frame
    double sum = 0.0, sum2 = 0.0;
    std::set<std::uint32_t> colours;
    const size_t n = static_cast<size_t>(size.width) * size.height;
    for (size_t i = 0; i < n; ++i) {
      const std::uint8_t* p = image.rgb.data() + 3 * i;
      const double lum = 0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2];
      sum += lum;
      sum2 += lum * lum;
      colours.insert(p[0] << 16 | p[1] << 8 | p[2]);
    }
    const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
    EXPECT_GT(colours.size(), 100u) << size.width;
    EXPECT_GT(sd, 20.0) << size.width;
    EXPECT_GT(mean, 30.0) << size.width;
    EXPECT_LT(mean, 230.0) << size.width;
  }
}

TEST_F(SceneRendererTest, TheEgoIsWherePhysicsPutsIt) {
  DDPLAN_REQUIRE_EGL(gl);
  for (const CameraMode camera : {CameraMode::kChase, CameraMode::kTop, CameraMode::kSide}) {
    RenderOptions options;
    options.camera = camera;
    options.overlays = ParseOverlays("none");
    SceneRenderer renderer(*gl, world_->model(), options);
    const Image& image = renderer.Render(world_->data(), world_->time());
    const std::array<double, 3> c = ChassisCentre(*world_);
    const auto px = renderer.Project(c);
    ASSERT_TRUE(px) << ToString(camera);
    ASSERT_GT((*px)[0], 0.0);
    ASSERT_LT((*px)[0], image.width);
    ASSERT_GT((*px)[1], 0.0);
    ASSERT_LT((*px)[1], image.height);
    EXPECT_GT(CarShare(image, (*px)[0], (*px)[1]), 0.8) << ToString(camera);
    // and the colour test tells the car from its surroundings: 1.2 m to its side is not it
    const auto beside = renderer.Project({c[0], c[1] + 1.2, 0.0});
    ASSERT_TRUE(beside);
    EXPECT_LT(CarShare(image, (*beside)[0], (*beside)[1]), 0.2) << ToString(camera);
  }
}

TEST_F(SceneRendererTest, TheEgoMovesInTheFrameWhenPhysicsMovesIt) {
  DDPLAN_REQUIRE_EGL(gl);
  RenderOptions options;
  options.camera = CameraMode::kTop;
  options.overlays = ParseOverlays("none");
  options.camera_params.heading_time_constant_s = 1e6;  // heading held: only position moves
  SceneRenderer renderer(*gl, world_->model(), options);
  renderer.Render(world_->data(), world_->time());
  const auto before = renderer.Project(ChassisCentre(*world_));
  world_->Step(250);  // 0.5 s at 2 m/s
  const Image& image = renderer.Render(world_->data(), world_->time());
  const auto after = renderer.Project(ChassisCentre(*world_));
  ASSERT_TRUE(before && after);
  EXPECT_GT(CarShare(image, (*after)[0], (*after)[1]), 0.8);
  // the top camera leads the car by a fixed distance: the car stays put in the frame
  EXPECT_NEAR((*after)[0], (*before)[0], 3.0);
  EXPECT_NEAR((*after)[1], (*before)[1], 3.0);
}

TEST_F(SceneRendererTest, TwoRendersOfOneStateAreByteIdentical) {
  DDPLAN_REQUIRE_EGL(gl);
  const OverlayFrame overlay = testing::MakeTestOverlay(world_->Ego().pose.x);
  RenderOptions options;
  SceneRenderer a(*gl, world_->model(), options);
  const Image first = a.Render(world_->data(), world_->time(), &overlay);
  const Image second = a.Render(world_->data(), world_->time(), &overlay);
  EXPECT_TRUE(first.rgb == second.rgb);
  // a fresh renderer (own scene, own GL resources) gives the same bytes
  SceneRenderer b(*gl, world_->model(), options);
  EXPECT_TRUE(b.Render(world_->data(), world_->time(), &overlay).rgb == first.rgb);
}

TEST_F(SceneRendererTest, OverlaysDrawWhereTheyBelong) {
  DDPLAN_REQUIRE_EGL(gl);
  OverlayFrame overlay = testing::MakeTestOverlay(world_->Ego().pose.x);
  // one wide, pure-green line across the road 1.5 m ahead of the car
  const double x = world_->Ego().pose.x + 1.5;
  overlay.paths.push_back({{{x, -0.5}, {x, 0.5}}, {0.0f, 1.0f, 0.0f, 1.0f}, 8.0f, 0.03});
  RenderOptions options;
  options.overlays = ParseOverlays("paths");
  SceneRenderer renderer(*gl, world_->model(), options);
  const Image& lines = renderer.Render(world_->data(), world_->time(), &overlay);
  const auto px = renderer.Project({x, 0.2, 0.03});
  ASSERT_TRUE(px);
  const std::uint8_t* p = lines.At(static_cast<int>((*px)[0]), static_cast<int>((*px)[1]));
  EXPECT_GT(p[1], 200);
  EXPECT_LT(p[0], 60);
  EXPECT_LT(p[2], 60);
  EXPECT_EQ(renderer.dropped_geoms(), 0);

  // each 2D overlay changes its own corner of the frame, and only when it is on
  const Image plain = renderer.Render(world_->data(), world_->time(), nullptr);
  const auto changed = [&](const Image& img, int x0, int y0, int x1, int y1) {
    int n = 0;
    for (int y = y0; y < y1; ++y) {
      for (int xx = x0; xx < x1; ++xx)
        n += !std::equal(img.At(xx, y), img.At(xx, y) + 3, plain.At(xx, y));
    }
    return static_cast<double>(n) / ((x1 - x0) * (y1 - y0));
  };
  for (const char* which : {"hud", "st", "speed"}) {
    options.overlays = ParseOverlays(which);
    SceneRenderer r(*gl, world_->model(), options);
    const Image img = r.Render(world_->data(), world_->time(), &overlay);
    const double hud = changed(img, 0, 0, 200, 120);
    const double st = changed(img, 400, 300, 630, 470);
    const double speed = changed(img, 10, 380, 180, 470);
    EXPECT_GT(std::string(which) == "hud"  ? hud
              : std::string(which) == "st" ? st
                                           : speed,
              0.2)
        << which;
    if (std::string(which) != "hud") {
      EXPECT_EQ(hud, 0.0) << which;
    }
    if (std::string(which) != "st") {
      EXPECT_EQ(st, 0.0) << which;
    }
    if (std::string(which) != "speed") {
      EXPECT_EQ(speed, 0.0) << which;
    }
  }
}

TEST_F(SceneRendererTest, StatusBadgeStandsOut) {
  DDPLAN_REQUIRE_EGL(gl);
  OverlayFrame overlay;
  RenderOptions options;
  options.overlays = ParseOverlays("hud");
  SceneRenderer renderer(*gl, world_->model(), options);
  // the badge, in the HUD's block top left: red for an emergency, amber for a fallback, and
  // a red frame edge
  const auto count = [](const Image& image, auto match) {
    int n = 0;
    for (int y = 0; y < 60; ++y) {
      for (int x = 0; x < 320; ++x) n += match(image.At(x, y));
    }
    return n;
  };
  const auto red = [](const std::uint8_t* p) { return p[0] > 180 && p[1] < 60 && p[2] < 60; };
  const auto amber = [](const std::uint8_t* p) { return p[0] > 200 && p[1] > 110 && p[2] < 60; };
  overlay.hud.status = "emergency";
  overlay.hud.status_level = StatusLevel::kEmergency;
  const Image emergency = renderer.Render(world_->data(), world_->time(), &overlay);
  EXPECT_GT(count(emergency, red), 300);
  const std::uint8_t* edge = emergency.At(320, 479);
  EXPECT_GT(edge[0], 180);
  EXPECT_LT(edge[1], 60);
  overlay.hud.status = "fallback";
  overlay.hud.status_level = StatusLevel::kFallback;
  const Image fallback = renderer.Render(world_->data(), world_->time(), &overlay);
  EXPECT_GT(count(fallback, amber), 300);
  EXPECT_LT(count(fallback, red), 20);
}

TEST_F(SceneRendererTest, PrettyQualityRenders) {
  DDPLAN_REQUIRE_EGL(gl);
  RenderOptions options;
  options.quality = Quality::kPretty;
  options.size = {320, 240};
  SceneRenderer renderer(*gl, world_->model(), options);
  const Image& image = renderer.Render(world_->data(), world_->time());
  const auto px = renderer.Project(ChassisCentre(*world_));
  ASSERT_TRUE(px);
  EXPECT_GT(CarShare(image, (*px)[0], (*px)[1], 2), 0.6);
}

TEST_F(SceneRendererTest, UnknownFollowBodyIsAnError) {
  DDPLAN_REQUIRE_EGL(gl);
  RenderOptions options;
  options.follow_body = "no_such_body";
  EXPECT_THROW(SceneRenderer(*gl, world_->model(), options), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::twin::render

namespace ddp::twin::render {
namespace {

// The HUD's share of a rendered frame: the same state rendered with only the HUD and with
// nothing on top, and the bounding box of every pixel that differs. The box, not the count:
// the block is translucent, so a viewer loses the scene under all of it, text or not; the
// box also holds the legend at its longest (kHudLegendRows futures and a "+N more" row).
TEST_F(SceneRendererTest, TheHudCoversAtMostFifteenPercentOfTheFrame) {
  DDPLAN_REQUIRE_EGL(gl);
  OverlayFrame overlay = testing::MakeTestOverlay(world_->Ego().pose.x);
  overlay.hud.notes.clear();
  for (int j = static_cast<int>(overlay.st.futures.size()); j < kHudLegendRows + 2; ++j) {
    overlay.st.futures.push_back({"pedestrian=crosses_late", 0.05, PaletteColour(j), {}});
  }
  for (const FrameSize size : {FrameSize{640, 480}, FrameSize{1280, 720}}) {
    RenderOptions hud_only;
    hud_only.size = size;
    hud_only.overlays = ParseOverlays("hud");
    RenderOptions bare = hud_only;
    bare.overlays = ParseOverlays("none");
    SceneRenderer with(*gl, world_->model(), hud_only), without(*gl, world_->model(), bare);
    const Image a = with.Render(world_->data(), world_->time(), &overlay);
    const Image b = without.Render(world_->data(), world_->time(), &overlay);
    const testing::Box box = testing::ChangedBox(a, b);
    ASSERT_GT(box.count, 0) << size.width;
    const double share = static_cast<double>(box.x1 - box.x0) * (box.y1 - box.y0) /
                         (static_cast<double>(size.width) * size.height);
    EXPECT_LE(share, 0.15) << size.width << "x" << size.height;
    RecordProperty("hud_share_" + std::to_string(size.width), std::to_string(share));
    std::printf("HUD box at %dx%d: %dx%d px, %.1f %% of the frame\n", size.width, size.height,
                box.x1 - box.x0, box.y1 - box.y0, 100.0 * share);
  }
}

}  // namespace
}  // namespace ddp::twin::render
