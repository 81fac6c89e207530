#include "twin/render/clip_recorder.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>

#include "twin/render/text.h"
#include "twin/render/text_layer.h"
#include "gl_test_support.h"
#include "render_test_world.h"
#include "twin/render/mp4_encoder.h"
#include "twin/render/png_io.h"

namespace ddp::twin::render {
namespace {

namespace fs = std::filesystem;

// ffprobe's key=value lines for a clip: width, height, nb_read_frames, duration
std::map<std::string, std::string> Probe(const fs::path& clip) {
  const std::string cmd =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=width,height,nb_read_frames,codec_name,pix_fmt -show_entries format=duration "
      "-of default=noprint_wrappers=1 " +
      clip.string();
  std::map<std::string, std::string> out;
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return out;
  char line[256];
  while (std::fgets(line, sizeof line, p) != nullptr) {
    std::string s(line);
    while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
    const size_t eq = s.find('=');
    if (eq != std::string::npos) out[s.substr(0, eq)] = s.substr(eq + 1);
  }
  pclose(p);
  return out;
}

class ClipRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("clip_recorder_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  // the test world back at t = 0, where a recording starts
  static std::unique_ptr<World> FreshWorld() {
    auto w = testing::MakeTestWorld();
    w->Reset({-2.0, -0.3, 0.0}, 2.0);
    w->SetAgentPose(0, {1.5, 0.75, -1.5707963});
    w->SetAgentPose(1, {6.0, 0.3, 3.14159265});
    return w;
  }
  // steps `world` to t_end, recording with `rec` if given
  static void Run(World* world, double t_end, ClipRecorder* rec) {
    const OverlayFrame overlay = testing::MakeTestOverlay(world->Ego().pose.x);
    if (rec) rec->OnPhysicsStep(world->data(), world->time(), overlay);
    const int steps = static_cast<int>(std::lround(t_end / world->timestep()));
    for (int k = 0; k < steps; ++k) {
      world->Step(1);
      if (rec) {
        rec->OnPhysicsStep(world->data(), world->time(), overlay);
        if (k == steps / 2) rec->KeepFrame("reveal");
      }
    }
  }
  ClipOptions Options() const {
    ClipOptions o;
    o.render.size = {320, 240};
    o.fps = 30.0;
    return o;
  }
  fs::path dir_;
};

TEST_F(ClipRecorderTest, ClipFramesAndDurationAreSimTimeTimesFps) {
  DDPLAN_REQUIRE_EGL(gl);
  ClipOptions o = Options();
  o.mp4 = dir_ / "clip.mp4";
  o.frames_dir = dir_ / "frames";
  o.sheet = dir_ / "sheet.png";
  auto world = FreshWorld();
  ClipSummary s;
  {
    ClipRecorder rec(world->model(), world->timestep(), o);
    Run(world.get(), 2.0, &rec);
    s = rec.Finish(world->time());
    EXPECT_EQ(rec.KeptFrames().size(), 3u);  // start, reveal, end
    // the sheet: those three and two spares where the gaps were widest, in time order
    const std::vector<SheetFrame> tiles = rec.SheetFrames();
    ASSERT_EQ(tiles.size(), 5u);
    for (size_t i = 1; i < tiles.size(); ++i) EXPECT_LT(tiles[i - 1].time_s, tiles[i].time_s);
    int spares = 0;
    for (const SheetFrame& f : tiles) spares += f.label.empty();
    EXPECT_EQ(spares, 2);
  }
  EXPECT_EQ(s.frames, 60);
  EXPECT_DOUBLE_EQ(s.duration_s, 2.0);
  EXPECT_EQ(s.rendered, 61);  // the frame at t = 2.0 starts at the end: not in the clip
  EXPECT_EQ(s.dropped_geoms, 0);
  const auto probe = Probe(o.mp4);
  EXPECT_EQ(probe.at("codec_name"), "h264");
  EXPECT_EQ(probe.at("pix_fmt"), "yuv420p");
  EXPECT_EQ(probe.at("width"), "320");
  EXPECT_EQ(probe.at("height"), "240");
  EXPECT_EQ(probe.at("nb_read_frames"), "60");
  EXPECT_NEAR(std::stod(probe.at("duration")), 2.0, 1e-3);

  int pngs = 0;
  for (const auto& entry : fs::directory_iterator(o.frames_dir)) {
    ++pngs;
    if (entry.path().filename() == "frame_000059.png") {
      const Image last = ReadPng(entry.path());
      EXPECT_EQ(last.width, 320);
      EXPECT_EQ(last.height, 240);
    }
  }
  EXPECT_EQ(pngs, 60);
  const Image sheet = ReadPng(o.sheet);
  EXPECT_EQ(sheet.width, 6 + 5 * (160 + 6));  // five tiles in a row, half size
  Font font(SansFontPath());  // the caption strip: a line of the tile's text size, a margin
  EXPECT_EQ(sheet.height, 6 + 120 + font.LineHeight(TextPixels(120)) + TextPixels(120) / 2 + 6);
  // nothing but the outputs in the folder: no temporary or log files left
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 3);
}

TEST_F(ClipRecorderTest, AClipEndingBetweenFramesHoldsTheFramesStartedBeforeIt) {
  DDPLAN_REQUIRE_EGL(gl);
  ClipOptions o = Options();
  o.frames_dir = dir_ / "frames";
  auto world = FreshWorld();
  ClipRecorder rec(world->model(), world->timestep(), o);
  Run(world.get(), 1.01, &rec);
  EXPECT_EQ(rec.Finish(world->time()).frames, 31);  // ceil(1.01 · 30)
}

TEST_F(ClipRecorderTest, RecordingDoesNotChangeThePhysics) {
  DDPLAN_REQUIRE_EGL(gl);
  auto plain = FreshWorld();
  Run(plain.get(), 1.0, nullptr);
  auto filmed = FreshWorld();
  ClipOptions o = Options();
  o.mp4 = dir_ / "clip.mp4";
  ClipRecorder rec(filmed->model(), filmed->timestep(), o);
  Run(filmed.get(), 1.0, &rec);
  rec.Finish(filmed->time());
  const mjModel& m = plain->model();
  EXPECT_EQ(std::memcmp(plain->data().qpos, filmed->data().qpos, sizeof(mjtNum) * m.nq), 0);
  EXPECT_EQ(std::memcmp(plain->data().qvel, filmed->data().qvel, sizeof(mjtNum) * m.nv), 0);
  EXPECT_EQ(plain->data().time, filmed->data().time);
}

TEST_F(ClipRecorderTest, AnAbandonedClipLeavesNothing) {
  DDPLAN_REQUIRE_EGL(gl);
  ClipOptions o = Options();
  o.mp4 = dir_ / "clip.mp4";
  auto world = FreshWorld();
  {
    ClipRecorder rec(world->model(), world->timestep(), o);
    Run(world.get(), 0.3, &rec);
  }  // no Finish: a run that failed
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(ClipRecorderTest, KeepTimesSelectTheSameFramesInEveryRun) {
  DDPLAN_REQUIRE_EGL(gl);
  ClipOptions o = Options();
  o.sheet = dir_ / "sheet.png";
  o.keep_times = {0.5, 1.0};
  auto world = FreshWorld();
  ClipRecorder rec(world->model(), world->timestep(), o);
  Run(world.get(), 1.5, &rec);
  rec.Finish(world->time());
  std::vector<double> times;
  for (const SheetFrame& f : rec.KeptFrames()) times.push_back(f.time_s);
  // start, reveal (0.75 s), the two asked for, end
  ASSERT_EQ(times.size(), 5u);
  EXPECT_DOUBLE_EQ(times[0], 0.0);
  EXPECT_DOUBLE_EQ(times[1], 0.5);
  EXPECT_NEAR(times[2], 0.75, 1.0 / 30);
  EXPECT_DOUBLE_EQ(times[3], 1.0);
  EXPECT_DOUBLE_EQ(times[4], 1.5);
}

TEST_F(ClipRecorderTest, MissingFfmpegIsFoundBeforeAnyRendering) {
  const std::string path = std::getenv("PATH") ? std::getenv("PATH") : "";
  setenv("PATH", (dir_ / "empty").c_str(), 1);
  ClipOptions o = Options();
  o.mp4 = dir_ / "clip.mp4";
  auto world = FreshWorld();
  EXPECT_THROW(CheckFfmpeg(), FfmpegUnavailable);
  EXPECT_THROW(ClipRecorder(world->model(), world->timestep(), o), FfmpegUnavailable);
  setenv("PATH", path.c_str(), 1);
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(ClipRecorderTest, BadOptionsNameTheOption) {
  ClipOptions o = Options();
  o.mp4 = dir_ / "clip.mp4";
  const auto message = [](const ClipOptions& opts) {
    try {
      ValidateClipOptions(opts);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  ClipOptions bad = o;
  bad.fps = 0.0;
  EXPECT_EQ(message(bad).rfind("--fps", 0), 0u) << message(bad);
  bad = o;
  bad.render.size = {321, 240};
  EXPECT_EQ(message(bad).rfind("--size", 0), 0u) << message(bad);
  EXPECT_EQ(message(o), "");
}

}  // namespace
}  // namespace ddp::twin::render
