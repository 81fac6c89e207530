// `twin run --compare` (twin/sweep/compare_video.cc): the three planners in one video. Its
// panels have the single runs' frame counts (so the same sim times: frame k is at k / fps in
// every panel), the video as many frames as the longest, each run's metrics are the single
// run's, --json writes the three as a list, and bad option combinations exit 2 naming the
// option, writing nothing. A 1 s scenario at 160×120, 10 fps, to stay short.

#include "twin/sweep/compare_video.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "tests/skip_or_fail.h"
#include "tests/spawn_program.h"
#include "tests/twin/crossing_scenario.h"
#include "tests/twin/twin_cli_runner.h"
#include "twin/render/gl_context.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Quote;
using testing::ReadAll;

class CompareCliTest : public testing::CrossingFolderTest {
 protected:
  CompareCliTest() : CrossingFolderTest("twin_compare_", "compare") {}
};

TEST_F(CompareCliTest, BadCombinationsExit2NamingTheOptionAndWriteNothing) {
  const std::string base = "run " + Quote(scenario_) + " --json " + Quote(Out("m.json"));
  const std::string clip = " --clip " + Quote(Out("c.mp4"));
  const std::vector<std::pair<std::string, std::string>> bad = {
      {base + clip + " --compare --planner multi", "--planner"},
      {base + " --compare", "--clip"},
      {base + " --compare --sheet " + Quote(Out("s.png")), "--clip"},
      {base + clip + " --compare --bridge serial:/dev/null", "--bridge"},
      {base + clip + " --compare --frames " + Quote(Out("f")), "--frames"},
      {base + clip + " --compare --log " + Quote(Out("l.jsonl")), "--log"},
      {base + clip + " --compare --size 2048x2048", "--size"},
  };
  for (const auto& [args, option] : bad) {
    const testing::CliRun r = Twin(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(option), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_TRUE(fs::is_empty(dir_ / "out")) << args << " wrote something";
  }
}

json Deterministic(json m) {
  m.erase("plan_ms");
  m.erase("wall_time_s");
  return m;
}

long FramesOf(const fs::path& mp4, const fs::path& probe, int* width = nullptr) {
  EXPECT_EQ(ddp::test::RunProgram(
                {"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                 "-show_entries", "stream=nb_read_frames,width", "-of", "json", mp4.string()},
                {probe, {}, {}, false}),
            0);
  const json s = json::parse(ReadAll(probe)).at("streams").at(0);
  if (width != nullptr) *width = s.at("width").get<int>();
  return std::stol(s.at("nb_read_frames").get<std::string>());
}

TEST_F(CompareCliTest, PanelsAreTheSingleRunsFrameForFrameAndTheirMetrics) {
  try {
    render::ProbeGl(render::GlBackend::kEgl);
  } catch (const render::GlUnavailable& e) {
    DDPLAN_SKIP_OR_FAIL() << "no EGL display on this machine: " << e.what();
  }
  const std::string common = "run " + Quote(scenario_) + " --seed 4 --size 160x120 --fps 10";
  std::vector<json> single;
  std::vector<long> single_frames;
  for (const char* planner : {"multi", "most_likely", "conservative"}) {
    const std::string p = planner;
    const testing::CliRun r = Twin(common + " --planner " + p + " --json " +
                                   Quote(Out(p + ".json")) + " --clip " + Quote(Out(p + ".mp4")));
    ASSERT_EQ(r.status, 0) << r.err;
    single.push_back(json::parse(ReadAll(Out(p + ".json"))));
    single_frames.push_back(FramesOf(Out(p + ".mp4"), dir_ / "probe.json"));
  }
  const testing::CliRun r =
      Twin(common + " --compare --json " + Quote(Out("compare.json")) + " --clip " +
           Quote(Out("compare.mp4")) + " --sheet " + Quote(Out("compare.png")));
  ASSERT_EQ(r.status, 0) << r.err;

  // the metrics: a list of the three, each the single run's bits but for the wall clock
  const json all = json::parse(ReadAll(Out("compare.json")));
  ASSERT_TRUE(all.is_array());
  ASSERT_EQ(all.size(), 3u);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(Deterministic(all[i]), Deterministic(single[i])) << i;

  // each panel's frames, as the summary reports them, are the single run's
  const std::regex clip_line("clip +([0-9]+) frames");
  std::vector<long> panel_frames;
  for (auto it = std::sregex_iterator(r.out.begin(), r.out.end(), clip_line);
       it != std::sregex_iterator(); ++it) {
    panel_frames.push_back(std::stol((*it)[1]));
  }
  EXPECT_EQ(panel_frames, single_frames) << r.out;
  // the video: three 160 px panels side by side, as long as the longest run
  int width = 0;
  EXPECT_EQ(FramesOf(Out("compare.mp4"), dir_ / "probe.json", &width),
            *std::max_element(single_frames.begin(), single_frames.end()));
  EXPECT_EQ(width, 3 * 160);
  EXPECT_GT(fs::file_size(Out("compare.png")), 0u);
  // each planner's summary, and nothing temporary left
  for (const char* planner : {"multi", "most_likely", "conservative"}) {
    EXPECT_NE(r.out.find(std::string("planner       ") + planner), std::string::npos) << r.out;
  }
  for (const auto& e : fs::directory_iterator(dir_ / "out")) {
    EXPECT_NE(e.path().filename().string().front(), '.') << "left: " << e.path();
  }
}

}  // namespace
}  // namespace ddp::twin
