// Off-screen rendering cost (issue 11 targets, on the 2-core machine without a GPU):
// 640x480 with every overlay >= 30 frames/s end to end, 1280x720 >= 15, a 10 s 640x480 clip
// under 0.5 MB. "End to end" is one frame's physics (1/30 s of steps) + render + read-back +
// flip + pipe to ffmpeg, which encodes in its own process.
//
//   build/bin/twin_render_bench --benchmark_counters_tabular=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "render_test_world.h"
#include "twin/render/clip_recorder.h"
#include "twin/render/gl_context.h"
#include "twin/render/hud.h"
#include "twin/render/mp4_encoder.h"
#include "twin/render/panel_video.h"
#include "twin/render/scene_renderer.h"
#include "twin/render/text.h"
#include "twin/sweep/compare_video.h"

namespace ddp::twin::render {
namespace {

namespace fs = std::filesystem;

// one EGL context for the whole run (never destroyed: see tests/twin/render/gl_test_support.h)
GlContext* Gl(benchmark::State& state) {
  static GlContext* gl = [] {
    try {
      return new GlContext(GlBackend::kEgl);
    } catch (const GlUnavailable&) {
      return static_cast<GlContext*>(nullptr);
    }
  }();
  if (gl == nullptr) state.SkipWithError("no EGL display");
  return gl;
}

fs::path TempClip(const char* name) {
  return fs::temp_directory_path() / (std::string("twin_render_bench_") + name + ".mp4");
}

// render + read-back + flip only, every overlay
void BM_RenderReadBack(benchmark::State& state) {
  GlContext* gl = Gl(state);
  if (gl == nullptr) return;
  auto world = testing::MakeTestWorld();
  RenderOptions options;
  options.size = {static_cast<int>(state.range(0)), static_cast<int>(state.range(1))};
  SceneRenderer renderer(*gl, world->model(), options);
  const OverlayFrame overlay = testing::MakeTestOverlay(world->Ego().pose.x);
  double t = world->time();
  for (auto _ : state) {
    benchmark::DoNotOptimize(renderer.Render(world->data(), t, &overlay).rgb.data());
    t += 1.0 / 30;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RenderReadBack)
    ->Args({640, 480})
    ->Args({1280, 720})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// the HUD alone (CPU: FreeType's cached glyphs blended into a frame), with a two-future legend
void BM_Hud(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  Fonts fonts;
  const OverlayFrame overlay = testing::MakeTestOverlay(0.0);
  Image image(w, h, 77, 77, 77);
  double t = 0.0;
  for (auto _ : state) {
    DrawHud(overlay.hud, overlay.st.futures, t, &fonts, &image);
    benchmark::DoNotOptimize(image.rgb.data());
    t += 1.0 / 30;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Hud)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMicrosecond);

// physics for one 30 fps frame + render + read-back + encode, every overlay
void BM_FrameEndToEnd(benchmark::State& state) {
  GlContext* gl = Gl(state);
  if (gl == nullptr) return;
  auto world = testing::MakeTestWorld();
  RenderOptions options;
  options.size = {static_cast<int>(state.range(0)), static_cast<int>(state.range(1))};
  SceneRenderer renderer(*gl, world->model(), options);
  OverlayFrame overlay = testing::MakeTestOverlay(world->Ego().pose.x);
  const fs::path clip = TempClip("frame");
  Mp4Encoder encoder(clip, options.size.width, options.size.height);
  const int steps = static_cast<int>(std::lround(1.0 / (30.0 * world->timestep())));
  for (auto _ : state) {
    world->Step(steps);
    overlay.speed.t.push_back(world->time());
    overlay.speed.v.push_back(world->Ego().speed);
    encoder.Write(renderer.Render(world->data(), world->time(), &overlay));
  }
  state.SetItemsProcessed(state.iterations());
  encoder.Close();  // after the timed loop: the per-frame figure leaves out ffmpeg's tail
  fs::remove(clip);
}
BENCHMARK(BM_FrameEndToEnd)
    ->Args({640, 480})
    ->Args({1280, 720})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(4.0)  // past x264's start-up latency: the steady state of a clip
    ->UseRealTime();

// a whole 10 s 640x480 clip through ClipRecorder (frames at physics-step resolution), ffmpeg
// finishing included: frames per wall second and the file's size
// records the bench's 10 s drive into a clip of `o`: the frames written
double Record10s(const ClipOptions& o) {
  auto world = testing::MakeTestWorld();
  world->Reset({-8.0, -0.3, 0.0}, 2.0);
  world->SetAgentPose(0, {1.5, 0.75, -1.5707963});
  world->SetAgentPose(1, {6.0, 0.3, 3.14159265});
  ClipRecorder rec(world->model(), world->timestep(), o);
  OverlayFrame overlay = testing::MakeTestOverlay(world->Ego().pose.x);
  rec.OnPhysicsStep(world->data(), world->time(), overlay);
  const int steps = static_cast<int>(std::lround(10.0 / world->timestep()));
  for (int k = 1; k <= steps; ++k) {
    world->Step(1);
    if (k % 10 == 0) {  // the 50 Hz tick: speed trace and plan overlays move with the car
      overlay = testing::MakeTestOverlay(world->Ego().pose.x);
    }
    rec.OnPhysicsStep(world->data(), world->time(), overlay);
  }
  return static_cast<double>(rec.Finish(world->time()).frames);
}

void BM_Clip10s(benchmark::State& state) {
  if (Gl(state) == nullptr) return;
  const fs::path clip = TempClip("clip");
  double bytes = 0.0, frames = 0.0;
  for (auto _ : state) {
    ClipOptions o;
    o.mp4 = clip;
    frames += Record10s(o);
    bytes = static_cast<double>(fs::file_size(clip));
  }
  state.counters["frames_per_wall_s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["clip_MB"] = bytes / 1e6;
  fs::remove(clip);
}
BENCHMARK(BM_Clip10s)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// `twin run --compare`'s video work for a 10 s run: three panels recorded one after another
// (crf kPanelCrf, as RunCompare does), then composed side by side (render::StackPanels); the
// rate counts frames of the composed video (each holds three panels) per wall second
void BM_Compare10s(benchmark::State& state) {
  if (Gl(state) == nullptr) return;
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const fs::path out = TempClip("compare");
  double frames = 0.0, bytes = 0.0;
  for (auto _ : state) {
    ScratchFiles scratch;
    std::vector<fs::path> panels;
    double longest = 0.0;
    for (int i = 0; i < 3; ++i) {
      ClipOptions o;
      o.render.size = {w, h};
      o.mp4 = panels.emplace_back(scratch.Add(out, "panel", ".mp4"));
      o.crf = kPanelCrf;
      longest = std::max(longest, Record10s(o));
    }
    Mp4Options mp4;
    StackPanels(panels, {"multi", "most_likely", "conservative"}, ChoosePanelLayout({w, h}, 3), out,
                mp4);
    frames += longest;
    bytes = static_cast<double>(fs::file_size(out));
  }
  state.counters["frames_per_wall_s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["clip_MB"] = bytes / 1e6;
  fs::remove(out);
}
BENCHMARK(BM_Compare10s)->Args({640, 480})->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace ddp::twin::render
