// Clips of episodes (twin/clip/clip_session.cc) and `twin run --clip` (twin/cli/twin_main.cc): the
// options parse with one message naming the option, bad values exit 2 and write nothing, a
// clip's frame count and duration are sim time × fps (ffprobe), the sheet has the size of its
// key frames, and a run with a clip gives the same metrics and plans as one without.
// GL tests skip only where no EGL display exists; they run a 1 s scenario to stay short.

#include "twin/clip/clip_session.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/skip_or_fail.h"
#include "tests/spawn_program.h"
#include "tests/twin/crossing_scenario.h"
#include "tests/twin/twin_cli_runner.h"
#include "twin/render/contact_sheet.h"
#include "twin/render/gl_context.h"
#include "twin/render/png_io.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// --- ParseClipRequest: no GL, no files ---

struct BadOption {
  std::string option, value;
};

void Set(ClipRequest* r, const BadOption& b) {
  if (b.option == "--size") r->size = b.value;
  if (b.option == "--fps") r->fps = b.value;
  if (b.option == "--camera") r->camera = b.value;
  if (b.option == "--overlay") r->overlay = b.value;
  if (b.option == "--quality") r->quality = b.value;
  if (b.option == "--gl") r->gl = b.value;
}

// --fps below 1: a frame's physics step overflows (1e-20 ran forever in FirstFrameAtOrAfter)
const std::vector<BadOption> kBadOptions = {
    {"--size", "641x480"}, {"--size", "640"},  {"--size", "8x8"},    {"--fps", "0"},
    {"--fps", "abc"},      {"--fps", "500"},   {"--camera", "fish"}, {"--overlay", "hud,foo"},
    {"--quality", "ugly"}, {"--gl", "vulkan"}, {"--fps", "1e-20"},   {"--fps", "0.5"},
    {"--fps", "240.5"},
};

TEST(ParseClipRequest, DefaultsAreTheDocumentedOnes) {
  ClipRequest r;
  r.clip = "out.mp4";
  const render::ClipOptions o = ParseClipRequest(r);
  EXPECT_EQ(o.render.size.width, 640);
  EXPECT_EQ(o.render.size.height, 480);
  EXPECT_EQ(o.fps, 30.0);
  EXPECT_EQ(o.render.camera, render::CameraMode::kChase);
  EXPECT_EQ(o.render.quality, render::Quality::kFast);
  EXPECT_EQ(render::ToString(o.render.overlays), "all");
  EXPECT_EQ(o.gl, render::GlBackend::kEgl);
  EXPECT_EQ(o.mp4, "out.mp4");
}

TEST(ParseClipRequest, ReadsEveryOption) {
  ClipRequest r;
  r.sheet = "s.png";
  r.size = "320x240";
  r.fps = "12.5";
  r.camera = "top";
  r.quality = "pretty";
  r.overlay = "hud,st";
  r.gl = "osmesa";
  const render::ClipOptions o = ParseClipRequest(r);
  EXPECT_EQ(o.render.size.width, 320);
  EXPECT_EQ(o.fps, 12.5);
  EXPECT_EQ(o.render.camera, render::CameraMode::kTop);
  EXPECT_EQ(o.render.quality, render::Quality::kPretty);
  EXPECT_TRUE(o.render.overlays.hud && o.render.overlays.st);
  EXPECT_FALSE(o.render.overlays.paths || o.render.overlays.speed);
  EXPECT_EQ(o.gl, render::GlBackend::kOsmesa);
}

TEST(ParseClipRequest, FpsAcceptsItsDocumentedBounds) {
  for (const char* fps : {"1", "240"}) {
    ClipRequest r;
    r.clip = "out.mp4";
    r.fps = fps;
    EXPECT_EQ(ParseClipRequest(r).fps, std::stod(fps));
  }
}

TEST(ParseClipRequest, BadValuesNameTheOption) {
  for (const BadOption& b : kBadOptions) {
    ClipRequest r;
    r.clip = "out.mp4";
    Set(&r, b);
    try {
      ParseClipRequest(r);
      ADD_FAILURE() << b.option << " " << b.value << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(b.option, 0), 0u) << e.what();
    }
  }
}

TEST(ParseClipRequest, OutputsMustHaveTheirExtension) {
  ClipRequest r;
  r.clip = "out.avi";
  EXPECT_THROW(ParseClipRequest(r), std::invalid_argument);
  r.clip.clear();
  r.sheet = "sheet.jpg";
  EXPECT_THROW(ParseClipRequest(r), std::invalid_argument);
}

TEST(PreflightClip, AMissingDirectoryNamesTheOption) {
  ClipRequest r;
  r.clip = "/nonexistent-dir-of-a-test/out.mp4";
  try {
    PreflightClip(ParseClipRequest(r));
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("--clip"), std::string::npos) << e.what();
  }
}

// --frames wrote over an earlier run's frames (issue 18): a folder with anything in it is refused
TEST(PreflightClip, FramesRefuseAFolderThatIsNotEmpty) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / ("frames_full_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "frame_000000.png") << "an earlier run's";
  ClipRequest r;
  r.frames = dir.string();
  try {
    PreflightClip(ParseClipRequest(r));
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--frames " + dir.string() +
                                         ": not empty (frames never replace files: give a new "
                                         "or an empty folder)");
  }
  EXPECT_EQ(testing::ReadAll(dir / "frame_000000.png"), "an earlier run's");
  std::filesystem::remove_all(dir);
}

// --- the command line ---

using testing::Quote;
using testing::ReadAll;
using Cli = testing::CliRun;

// whether an EGL context can be made here, and why not (once per process)
const std::string& NoEglReason() {
  static const std::string why = [] {
    try {
      render::ProbeGl(render::GlBackend::kEgl);
      return std::string();
    } catch (const render::GlUnavailable& e) {
      return std::string(e.what());
    }
  }();
  return why;
}

#define REQUIRE_EGL()         \
  if (!NoEglReason().empty()) \
  DDPLAN_SKIP_OR_FAIL() << "no EGL display on this machine: " << NoEglReason()

class ClipCliTest : public testing::CrossingFolderTest {
 protected:
  ClipCliTest() : CrossingFolderTest("twin_clip_", "clip_crossing") {}
};

TEST_F(ClipCliTest, BadOptionValuesExit2NamingTheOptionAndWriteNothing) {
  for (const BadOption& b : kBadOptions) {
    const Cli r = Twin("run " + Quote(scenario_) + " --clip " + Quote(Out("c.mp4")) + " --sheet " +
                       Quote(Out("s.png")) + " --frames " + Quote(Out("frames")) + " --json " +
                       Quote(Out("m.json")) + " " + b.option + " " + b.value);
    EXPECT_EQ(r.status, 2) << b.option << " " << b.value << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(b.option), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_TRUE(OutEmpty()) << b.option << " " << b.value << " wrote something";
  }
}

TEST_F(ClipCliTest, AMissingFfmpegExits2BeforeTheRun) {
  const Cli r = Twin("run " + Quote(scenario_) + " --clip " + Quote(Out("c.mp4")) + " --json " +
                         Quote(Out("m.json")),
                     "PATH=/nonexistent");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("ffmpeg"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << "the run started: " << r.out;
  EXPECT_TRUE(OutEmpty());
}

// metrics without the wall-clock fields, plan lines without their solve times
json Deterministic(json metrics) {
  metrics.erase("plan_ms");
  metrics.erase("wall_time_s");
  return metrics;
}
std::vector<json> Plans(const fs::path& log) {
  std::vector<json> plans;
  std::istringstream in(ReadAll(log));
  for (std::string line; std::getline(in, line);) {
    json p = json::parse(line);
    p["stats"].erase("solve_ms");
    plans.push_back(std::move(p));
  }
  return plans;
}

TEST_F(ClipCliTest, ClipHasSimTimeTimesFpsFramesAndTheRunIsUnchanged) {
  REQUIRE_EGL();
  const std::string common = "run " + Quote(scenario_) + " --seed 3";
  const Cli plain =
      Twin(common + " --json " + Quote(Out("m0.json")) + " --log " + Quote(Out("p0.jsonl")));
  ASSERT_EQ(plain.status, 0) << plain.err;
  const Cli clip = Twin(common + " --json " + Quote(Out("m1.json")) + " --log " +
                        Quote(Out("p1.jsonl")) + " --clip " + Quote(Out("c.mp4")) + " --sheet " +
                        Quote(Out("s.png")) + " --size 320x240 --fps 25");
  ASSERT_EQ(clip.status, 0) << clip.err;

  // bit-identical metrics (but wall clock) and plans
  const json m0 = json::parse(ReadAll(Out("m0.json")));
  const json m1 = json::parse(ReadAll(Out("m1.json")));
  EXPECT_EQ(Deterministic(m0), Deterministic(m1));
  const std::vector<json> p0 = Plans(Out("p0.jsonl")), p1 = Plans(Out("p1.jsonl"));
  EXPECT_FALSE(p0.empty());
  EXPECT_EQ(p0, p1);

  // the clip: ceil(sim time · fps) frames, lasting frames / fps
  const double sim = m1.at("sim_time_s").get<double>();
  const auto frames = static_cast<long>(std::ceil(sim * 25.0 - 1e-9));
  const fs::path probe = Out("probe.json");
  ASSERT_EQ(
      ddp::test::RunProgram({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                             "-show_entries", "stream=nb_read_frames,width,height:format=duration",
                             "-of", "json", Out("c.mp4").string()},
                            {probe, {}, {}, false}),
      0)
      << "ffprobe (scripts/install-deps.sh installs ffmpeg)";
  const json info = json::parse(ReadAll(probe));
  const json& stream = info.at("streams").at(0);
  EXPECT_EQ(stream.at("width").get<int>(), 320);
  EXPECT_EQ(stream.at("height").get<int>(), 240);
  EXPECT_EQ(std::stol(stream.at("nb_read_frames").get<std::string>()), frames);
  EXPECT_NEAR(std::stod(info.at("format").at("duration").get<std::string>()), frames / 25.0,
              0.5 / 25.0);

  // the sheet: one row of five tiles (start, first braking, reveal, closest approach, end;
  // spare frames for those that did not happen), fewer only if the clip has fewer frames
  const render::Image sheet = render::ReadPng(Out("s.png"));
  bool size_matches = false;
  for (int n = 5; n <= 5; ++n) {
    const std::vector<render::SheetFrame> tiles(n, {render::Image(320, 240), 0.0, ""});
    const render::Image expected =
        render::ComposeContactSheet(tiles, render::ClipOptions{}.sheet_layout);
    size_matches |= sheet.width == expected.width && sheet.height == expected.height;
  }
  EXPECT_TRUE(size_matches) << sheet.width << "x" << sheet.height;
  EXPECT_NE(clip.out.find("clip "), std::string::npos) << clip.out;
  // nothing temporary left beside the outputs
  for (const auto& e : fs::directory_iterator(dir_ / "out")) {
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
  }
}

TEST_F(ClipCliTest, FramesWritesOnePngPerFrameAndTheSheetAlone) {
  REQUIRE_EGL();
  const Cli r =
      Twin("run " + Quote(scenario_) + " --frames " + Quote(Out("frames")) + " --sheet " +
           Quote(Out("s.png")) + " --size 160x120 --fps 10 --json " + Quote(Out("m.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  const double sim = json::parse(ReadAll(Out("m.json"))).at("sim_time_s").get<double>();
  long pngs = 0;
  for (const auto& e : fs::directory_iterator(Out("frames")))
    pngs += e.path().extension() == ".png";
  EXPECT_EQ(pngs, static_cast<long>(std::ceil(sim * 10.0 - 1e-9)));
  EXPECT_GT(fs::file_size(Out("s.png")), 0u);
}

// The clip is part of the all-or-nothing commit (twin/io/output_files.h): metrics that fail to
// be written after the run leave no clip behind either. Provoked cheaply by a stand-in ffmpeg
// (it passes the libx264 check, writes a stub file where it is told) that also removes the
// --json folder, so renaming the metrics into place fails once the run is over; OSMesa at
// 32x24, 5 fps: a few frames.
TEST_F(ClipCliTest, MetricsFailingAfterTheRunLeaveNoClip) {
  fs::create_directories(dir_ / "bin");
  fs::create_directories(dir_ / "gone");
  const fs::path ffmpeg = dir_ / "bin" / "ffmpeg";
  std::ofstream(ffmpeg) << "#!/bin/sh\n"
                           "case \"$*\" in *encoder=libx264*) echo 'Encoder libx264'; exit 0;; esac\n"
                           "cat >/dev/null\n"
                           "for last; do :; done\n"
                           "printf 'not really an mp4' > \"$last\"\n"
                           "rm -rf " + Quote(dir_ / "gone") + "\n";
  fs::permissions(ffmpeg, fs::perms::owner_all);
  std::ofstream(Out("c.mp4")) << "old clip";
  const char* path = std::getenv("PATH");  // no shell to expand $PATH: ours, given whole
  const Cli r = Twin("run " + Quote(scenario_) + " --json " + Quote(dir_ / "gone" / "m.json") +
                         " --clip " + Quote(Out("c.mp4")) + " --gl osmesa --size 32x24 --fps 5",
                     "PATH=" + Quote(dir_ / "bin") + ":" + Quote(path ? path : "/usr/bin:/bin"));
  // not probed in this process: after an EGL context, an OSMesa probe here can fail
  if (r.status == 2 && r.err.rfind("twin: --gl", 0) == 0)
    DDPLAN_SKIP_OR_FAIL() << "no OSMesa: " << r.err;
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("--json"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("clip "), std::string::npos) << "the clip was not recorded: " << r.out;
  EXPECT_EQ(ReadAll(Out("c.mp4")), "old clip");  // not replaced
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir_ / "out")) names.insert(e.path().filename().string());
  EXPECT_EQ(names, (std::set<std::string>{"c.mp4"})) << "a temporary was left";
}

// SIGTERM during `run --clip`: the run ends braking and writes its outputs as before (the clip
// finished, the metrics), and leaves no temporary and no ffmpeg behind; exit 143
TEST_F(ClipCliTest, ASigtermEndsTheRunWithItsClipAndLeavesNoTemporaryOrChild) {
  REQUIRE_EGL();
  std::ofstream(scenario_) << testing::CrossingScenarioYaml("clip_crossing", "8.0", "crosses");
  const ddp::test::StoppedRun run = ddp::test::StopWhen(
      {(ddp::test::BinDir() / "twin").string(), "run", scenario_.string(), "--clip",
       Out("c.mp4").string(), "--json", Out("m.json").string()},
      {dir_ / "stdout.txt", dir_ / "stderr.txt", {}, false},
      [&](pid_t pid) {
        return ddp::test::NamesHolding(dir_ / "out", ".tmp-").size() >= 3 &&  // json, clip, own
               ddp::test::ProcessesInGroup(pid).size() >= 2;
      },
      SIGTERM);
  const std::string err = ReadAll(dir_ / "stderr.txt");
  EXPECT_TRUE(run.was_ready) << err;
  EXPECT_TRUE(run.exited) << "ended by the signal, not by twin";
  EXPECT_EQ(run.status, 143) << err;
  EXPECT_TRUE(run.left.empty()) << run.left.size() << " processes left";
  EXPECT_NE(err.find("stopped by SIGTERM at "), std::string::npos) << err;
  EXPECT_GT(fs::file_size(Out("c.mp4")), 0u);
  EXPECT_EQ(json::parse(ReadAll(Out("m.json"))).at("link_lost"), "stopped by SIGTERM");
  EXPECT_TRUE(ddp::test::NamesHolding(dir_ / "out", ".tmp-").empty());
}

}  // namespace
}  // namespace ddp::twin
