// SweepMedia (twin/sweep/sweep_media.cc) and `twin sweep --media`: comparison rows take each
// planner's frames at the multi run's times; a sweep with media writes a clip and a sheet per
// case and a comparison sheet per scenario × truth, and its metrics are those without media.

#include "twin/sweep/sweep_media.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/skip_or_fail.h"
#include "tests/spawn_program.h"
#include "tests/test_paths.h"
#include "tests/twin/crossing_scenario.h"
#include "twin/io/model_paths.h"
#include "twin/render/gl_context.h"
#include "twin/render/png_io.h"
#include "twin/render/subprocess.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

render::SheetFrame Frame(double t, std::uint8_t shade, const std::string& label = "") {
  return {render::Image(4, 4, shade, shade, shade), t, label};
}

TEST(RowAtTimes, TakesTheFrameAtEachReferenceTimeElseTheLast) {
  const std::vector<render::SheetFrame> reference = {Frame(0.0, 0, "start"),
                                                     Frame(1.0, 0, "reveal"), Frame(3.0, 0, "end")};
  // this run ended at 2 s; 1.0 s is within half a frame of 1.01 s at 30 fps
  const std::vector<render::SheetFrame> frames = {Frame(0.0, 10), Frame(1.01, 20),
                                                  Frame(2.0, 30, "end")};
  const render::SheetRow row = RowAtTimes("conservative", frames, reference, 30.0);
  EXPECT_EQ(row.title, "conservative");
  ASSERT_EQ(row.frames.size(), 3u);
  EXPECT_EQ(row.frames[0].image.rgb[0], 10);
  EXPECT_EQ(row.frames[1].image.rgb[0], 20);
  EXPECT_EQ(row.frames[1].label, "reveal");
  EXPECT_EQ(row.frames[2].image.rgb[0], 30);  // ended before 3 s: its last frame
  EXPECT_EQ(row.frames[2].time_s, 2.0);
}

TEST(SweepMediaStem, NamesScenarioTruthAndPlanner) {
  SweepCase c{ParseScenario(testing::CrossingScenarioYaml("media", "1.0", "crosses"), "t.yaml",
                            ModelsDir()),
              planner::PlannerKind::kMostLikely};
  EXPECT_EQ(SweepMedia::Stem(c), "media__ped-crosses__most_likely");
}

// a name is data: a stem that would leave the media folder is refused at the join, before any
// file is named (the parser refuses such a name already: FORMATS.md §3)
TEST(SweepMediaPaths, StayInsideTheMediaFolder) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("twin_sweep_media_paths_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  SweepCase c{ParseScenario(testing::CrossingScenarioYaml("media", "1.0", "crosses"), "t.yaml",
                            ModelsDir()),
              planner::PlannerKind::kMulti};
  const SweepMedia media(dir / "media", render::ClipOptions{});
  EXPECT_EQ(media.ComparisonPath(c), dir / "media" / "media__ped-crosses__compare.png");
  c.scenario.name = "../../ESCAPED";
  EXPECT_THROW(media.ComparisonPath(c), std::invalid_argument);
  EXPECT_THROW(media.Begin(c), std::invalid_argument);
  c.scenario.name = "sub/dir";
  EXPECT_THROW(media.Begin(c), std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir / "media"));
  fs::remove_all(dir);
}

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string Quote(const fs::path& p) { return "'" + p.string() + "'"; }

int Twin(const std::string& args) {
  std::vector<std::string> argv = {(ddp::test::BinDir() / "twin").string()};
  for (std::string& w : ddp::test::SplitWords(args)) argv.push_back(std::move(w));
  return ddp::test::RunProgram(argv);
}

// Why EGL cannot render here ("" if it can).
std::string NoEglReason() {
  try {
    render::ProbeGl(render::GlBackend::kEgl);
  } catch (const render::GlUnavailable& e) {
    return e.what();
  }
  return "";
}

// A fresh folder of the test's own holding crossing.yaml, `duration` s long.
fs::path FolderWithScenario(const std::string& name, const std::string& duration) {
  fs::path dir = fs::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "crossing.yaml")
      << testing::CrossingScenarioYaml("media", duration, "crosses");
  return dir;
}

TEST(SweepMediaCli, WritesClipsSheetsAndComparisonsWithUnchangedMetrics) {
  if (const std::string no = NoEglReason(); !no.empty()) {
    DDPLAN_SKIP_OR_FAIL() << "no EGL display on this machine: " << no;
  }
  const fs::path dir = FolderWithScenario("twin_sweep_media", "1.0");
  const fs::path scenario = dir / "crossing.yaml";

  ASSERT_EQ(Twin("sweep " + Quote(scenario) + " --json " + Quote(dir / "plain.json")), 0);
  ASSERT_EQ(Twin("sweep " + Quote(scenario) + " --json " + Quote(dir / "media.json") + " --media " +
                 Quote(dir / "media")),
            0);
  json plain = json::parse(ReadAll(dir / "plain.json"));
  json media = json::parse(ReadAll(dir / "media.json"));
  ASSERT_EQ(plain.size(), 6u);  // 2 truths × 3 planners
  for (json* all : {&plain, &media}) {
    for (json& m : *all) {
      m.erase("plan_ms");
      m.erase("wall_time_s");
    }
  }
  EXPECT_EQ(plain, media);

  for (const char* truth : {"ped-walks_on", "ped-crosses"}) {
    const std::string group = std::string("media__") + truth;
    for (const char* planner : {"multi", "most_likely", "conservative"}) {
      const std::string stem = group + "__" + planner;
      EXPECT_GT(fs::file_size(dir / "media" / (stem + ".mp4")), 0u) << stem;
      EXPECT_GT(fs::file_size(dir / "media" / (stem + ".png")), 0u) << stem;
    }
    // three rows of 320x240 tiles (640x480 frames shrunk by 2) with a caption strip each
    const render::Image compare = render::ReadPng(dir / "media" / (group + "__compare.png"));
    EXPECT_GT(compare.height, 3 * 240);
    EXPECT_LT(compare.height, 3 * 300);
    EXPECT_GT(compare.width, 2 * 320);
    // and the three clips side by side in one video
    EXPECT_GT(fs::file_size(dir / "media" / (group + "__compare.mp4")), 0u) << group;
  }
  for (const auto& e : fs::directory_iterator(dir / "media")) {
    EXPECT_NE(e.path().filename().string().front(), '.') << "a temporary was left: " << e.path();
  }
  fs::remove_all(dir);
}

// issue #18: `name: "../../ESCAPED"` made `sweep --media` write its clips and sheets outside the
// media folder; now the scenario is refused (exit 2, naming the field) before anything is made
TEST(SweepMediaCli, ANameThatIsAPathExits2AndWritesNothing) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("twin_sweep_escape_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "a" / "b");
  const fs::path scenario = dir / "a" / "b" / "escape.yaml";
  std::ofstream(scenario) << testing::CrossingScenarioYaml("../../ESCAPED", "1.0", "crosses");
  const fs::path media = dir / "a" / "b" / "media";
  render::SpawnOptions o;
  o.stderr_file = dir / "a" / "b" / "err.txt";
  EXPECT_EQ(render::RunProgram({(ddp::test::BinDir() / "twin").string(), "sweep", scenario.string(),
                                "--media", media.string()},
                               o),
            2);
  const std::string message = ReadAll(o.stderr_file);
  EXPECT_NE(message.find("escape.yaml: name: must be 1 to 64 characters"), std::string::npos)
      << message;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename().string().find("ESCAPED"), std::string::npos) << e.path();
  }
  EXPECT_TRUE(!fs::exists(media) || fs::is_empty(media));
  fs::remove_all(dir);
}

// SIGTERM while a clip is encoded (issue 18: an orphaned ffmpeg finished a 188 KB temporary):
// ffmpeg is stopped and reaped, the encoder's and the outputs' temporaries removed, exit 143
TEST(SweepMediaCli, ASigtermStopsFfmpegAndLeavesNoTemporary) {
  if (const std::string no = NoEglReason(); !no.empty()) {
    DDPLAN_SKIP_OR_FAIL() << "no EGL display on this machine: " << no;
  }
  const fs::path dir = FolderWithScenario("twin_sweep_sigterm", "8.0");
  const fs::path scenario = dir / "crossing.yaml";
  const fs::path media = dir / "media";
  const ddp::test::StoppedRun run = ddp::test::StopWhen(
      {(ddp::test::BinDir() / "twin").string(), "sweep", scenario.string(), "--media",
       media.string(), "--json", (dir / "all.json").string()},
      {dir / "out.txt", dir / "err.txt", {}, false},
      [&](pid_t pid) {
        return !ddp::test::NamesHolding(media, ".tmp-").empty() &&
               ddp::test::ProcessesInGroup(pid).size() >= 2;  // twin and its ffmpeg
      },
      SIGTERM);
  EXPECT_TRUE(run.was_ready) << ReadAll(dir / "err.txt");
  EXPECT_TRUE(run.exited) << "ended by the signal, not by twin";
  EXPECT_EQ(run.status, 143) << ReadAll(dir / "err.txt");
  EXPECT_TRUE(run.left.empty()) << run.left.size() << " processes left";
  EXPECT_TRUE(ddp::test::NamesHolding(media, ".tmp-").empty());
  EXPECT_TRUE(ddp::test::NamesHolding(dir, ".tmp-").empty());
  EXPECT_FALSE(fs::exists(dir / "all.json"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ddp::twin
