#pragma once

// A fixed world for render tests, the probe and the bench: the street scene, the car rolling
// along its lane, a pedestrian on the kerb ahead, a car agent oncoming, and overlays of the
// kind the episode loop will fill (two predicted paths, the ego plan, an ST inset, a speed
// trace, the HUD).

#include <cmath>
#include <memory>

#include "twin/car/car_config.h"
#include "twin/io/model_paths.h"
#include "twin/render/overlay_frame.h"
#include "twin/world/world.h"

namespace ddp::twin::render::testing {

inline std::unique_ptr<World> MakeTestWorld() {
  const std::filesystem::path models = ModelsDir();
  WorldOptions options;
  options.world_scale = LoadCarConfig(models / "car.yaml").geometry.world_scale;
  auto world =
      std::make_unique<World>(models, ScenePath(models, "street"),
                              std::vector<AgentBody>{{"ped", AgentKind::kPedestrian, 0.3, 0.3},
                                                     {"car", AgentKind::kCar, 0.58, 0.31}},
                              options);
  world->Reset({-2.0, -0.3, 0.0}, 2.0);
  world->SetAgentPose(0, {1.5, 0.75, -1.5707963});
  world->SetAgentPose(1, {6.0, 0.3, 3.14159265});
  world->Step(100);  // 0.2 s: rolling, wheels turned
  return world;
}

// overlays in world coordinates near the car, ST data of a two-future plan
inline OverlayFrame MakeTestOverlay(double car_x) {
  OverlayFrame o;
  o.hud = {"pedestrian_may_cross", "multi", "ped=crosses", 2.1, 1.0, 1.2, "ok",
           StatusLevel::kOk,       {},           0};
  const double probs[2] = {0.8, 0.2};
  for (int h = 0; h < 2; ++h) {
    Polyline p;
    p.colour = WithProbability(PaletteColour(h), probs[h]);
    for (int k = 0; k <= 40; ++k) {
      const double s = 0.1 * k;
      p.xy.push_back(h == 0 ? std::array<double, 2>{1.5 + s, 0.75}
                            : std::array<double, 2>{1.5, 0.75 - s * 0.6});
    }
    o.paths.push_back(p);
  }
  Polyline trunk{{}, {1.0f, 1.0f, 1.0f, 1.0f}, 4.0f, 0.03};
  Polyline branch_a{{}, PaletteColour(0), 3.0f, 0.03};
  Polyline branch_b{{}, PaletteColour(1), 3.0f, 0.03};
  for (int k = 0; k <= 20; ++k) trunk.xy.push_back({car_x + 0.1 * k, -0.3});
  for (int k = 20; k <= 50; ++k) branch_a.xy.push_back({car_x + 0.1 * k, -0.31});
  for (int k = 20; k <= 35; ++k) branch_b.xy.push_back({car_x + 0.1 * k, -0.29});
  o.paths.push_back(trunk);
  o.paths.push_back(branch_a);
  o.paths.push_back(branch_b);

  StFuture walks{"walks_on", 0.8, PaletteColour(0), {}};
  StFuture crosses{"crosses", 0.2, PaletteColour(1), {}};
  StBand band;
  for (int k = 0; k <= 10; ++k) {
    band.t.push_back(2.0 + 0.1 * k);
    band.s_lo.push_back(5.5);
    band.s_hi.push_back(6.2);
  }
  crosses.obstacles.push_back(band);
  o.st.futures = {walks, crosses};
  for (int k = 0; k <= 10; ++k) {
    o.st.trunk.t.push_back(0.1 * k);
    o.st.trunk.s.push_back(2.0 * 0.1 * k);
  }
  o.st.trunk.colour = {1.0f, 1.0f, 1.0f, 1.0f};
  StCurve a{{}, {}, PaletteColour(0)}, b{{}, {}, PaletteColour(1)};
  for (int k = 10; k <= 50; ++k) {
    a.t.push_back(0.1 * k);
    a.s.push_back(2.0 * 0.1 * k);
    b.t.push_back(0.1 * k);
    b.s.push_back(2.0 + std::min(3.2, 1.6 * (0.1 * k - 1.0)));
  }
  o.st.branches = {a, b};
  o.st.decision_time_s = 1.0;
  o.st.reveal_time_s = 1.2;
  for (int k = 0; k <= 20; ++k) {
    o.speed.t.push_back(0.01 * k);
    o.speed.v.push_back(2.0 - 0.01 * k);
  }
  return o;
}

}  // namespace ddp::twin::render::testing
