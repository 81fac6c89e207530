// Panels in one video (twin/render/panel_video.cc): the layout (side by side, stacked past
// 4096 px, refused naming --size when neither fits), captions scaled with the panel, and a
// composition of clips of different lengths: as many frames as the longest, each panel in
// its place, a panel whose clip ended holding its last frame, no temporary left.

#include "twin/render/panel_video.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/spawn_program.h"
#include "twin/render/png_io.h"

namespace ddp::twin::render {
namespace {

namespace fs = std::filesystem;

TEST(ChoosePanelLayout, SideBySideUntilTheRowIsTooWideThenStacked) {
  const PanelLayout row = ChoosePanelLayout({640, 480}, 3);
  EXPECT_TRUE(row.side_by_side);
  EXPECT_EQ(row.width, 1920);
  EXPECT_EQ(row.height, 480);
  const PanelLayout hd = ChoosePanelLayout({1280, 720}, 3);
  EXPECT_TRUE(hd.side_by_side);
  EXPECT_EQ(hd.width, 3840);
  const PanelLayout col = ChoosePanelLayout({1920, 1080}, 3);
  EXPECT_FALSE(col.side_by_side);
  EXPECT_EQ(col.width, 1920);
  EXPECT_EQ(col.height, 3240);
  try {
    ChoosePanelLayout({2048, 2048}, 3);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--size", 0), 0u) << e.what();
  }
  EXPECT_THROW(ChoosePanelLayout({640, 480}, 0), std::invalid_argument);
}

TEST(PanelCaption, GrowsWithThePanelAndHasEvenSides) {
  const Image small = PanelCaption("multi", 240), large = PanelCaption("multi", 1080);
  EXPECT_GT(large.height, 3 * small.height);
  EXPECT_LT(large.height, 1080 / 10);  // a caption, not a banner
  for (const Image* c : {&small, &large}) {
    EXPECT_EQ(c->width % 2, 0);
    EXPECT_EQ(c->height % 2, 0);
  }
}

TEST(ScratchFiles, RemovesItsFilesWhenItGoes) {
  const fs::path target = fs::path(::testing::TempDir()) / "scratch_target.mp4";
  fs::path a, b;
  {
    ScratchFiles scratch;
    a = scratch.Add(target, "panel", ".mp4");
    b = scratch.Add(target, "panel", ".mp4");
    EXPECT_NE(a, b);
    EXPECT_EQ(a.parent_path(), target.parent_path());
    EXPECT_EQ(a.filename().string().front(), '.');
    std::ofstream(a) << "x";
  }
  EXPECT_FALSE(fs::exists(a));
  EXPECT_FALSE(fs::exists(b));
}

// a clip of `frames` frames of one grey level
void SolidClip(const fs::path& path, int frames, std::uint8_t level) {
  Mp4Options o;
  o.fps = 10.0;
  Mp4Encoder enc(path, 64, 48, o);
  const Image frame(64, 48, level, level, level);
  for (int i = 0; i < frames; ++i) enc.Write(frame);
  enc.Close();
}

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(StackPanels, TheLongestClipSetsTheLengthAndEndedPanelsHoldTheirLastFrame) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("stack_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  SolidClip(dir / "a.mp4", 5, 40);
  SolidClip(dir / "b.mp4", 9, 130);
  SolidClip(dir / "c.mp4", 3, 220);
  Mp4Options o;
  o.fps = 10.0;
  StackPanels({dir / "a.mp4", dir / "b.mp4", dir / "c.mp4"}, {"multi", "most_likely", "cons"},
              ChoosePanelLayout({64, 48}, 3), dir / "out.mp4", o);
  // 9 frames, 192x48
  const fs::path probe = dir / "probe.csv";
  ASSERT_EQ(ddp::test::RunProgram({"ffprobe", "-v", "error", "-count_frames", "-select_streams",
                                   "v:0", "-show_entries", "stream=nb_read_frames,width,height",
                                   "-of", "csv=p=0", (dir / "out.mp4").string()},
                                  {probe, {}, {}, false}),
            0);
  EXPECT_EQ(ReadAll(probe), "192,48,9\n");
  // the last frame: every panel still shows its own grey (a and c hold theirs)
  ASSERT_EQ(ddp::test::RunProgram({"ffmpeg", "-v", "error", "-y", "-i", (dir / "out.mp4").string(),
                                   "-update", "1", (dir / "last.png").string()}),
            0);
  const Image last = ReadPng(dir / "last.png");
  const int expected[3] = {40, 130, 220};
  for (int p = 0; p < 3; ++p) {
    const std::uint8_t* px = last.At(64 * p + 32, 40);  // below the caption
    EXPECT_NEAR(px[0], expected[p], 8) << "panel " << p;
  }
  // only the inputs and the outputs: the captions and the temporary are gone
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_NE(e.path().filename().string().front(), '.') << e.path();
    ++files;
  }
  EXPECT_EQ(files, 6);
  EXPECT_THROW(StackPanels({dir / "a.mp4"}, {}, ChoosePanelLayout({64, 48}, 1), dir / "x.mp4", o),
               std::invalid_argument);
  fs::remove_all(dir);
}

TEST(StackPanels, AFailingFfmpegIsAnEncodeErrorAndLeavesNothing) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("stack_bad_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "not.mp4") << "not a video";
  Mp4Options o;
  EXPECT_THROW(
      StackPanels({dir / "not.mp4"}, {"x"}, ChoosePanelLayout({64, 48}, 1), dir / "out.mp4", o),
      EncodeError);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace ddp::twin::render
