#include "twin/render/png_io.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace ddp::twin::render {
namespace {

namespace fs = std::filesystem;

TEST(PngIoTest, RoundTripsPixelsExactly) {
  const fs::path dir = fs::path(::testing::TempDir()) / "png_io_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Image img(37, 21);
  for (size_t i = 0; i < img.rgb.size(); ++i) img.rgb[i] = static_cast<std::uint8_t>(i * 7);
  WritePng(dir / "a.png", img);
  const Image back = ReadPng(dir / "a.png");
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 21);
  EXPECT_TRUE(back.rgb == img.rgb);
  // written through a temporary file: only the target remains
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  EXPECT_EQ(n, 1);
}

TEST(PngIoTest, ErrorsNameTheFile) {
  try {
    ReadPng("/nonexistent/x.png");
    FAIL();
  } catch (const PngError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.png"), std::string::npos);
  }
  EXPECT_THROW(WritePng("/nonexistent/dir/x.png", Image(4, 4)), PngError);
}

TEST(PngIoTest, FrameWriterNumbersFrames) {
  const fs::path dir = fs::path(::testing::TempDir()) / "png_io_test_frames";
  fs::remove_all(dir);
  PngFrameWriter writer(dir);
  for (int k = 0; k < 3; ++k) writer.Write(Image(8, 6, static_cast<std::uint8_t>(k), 0, 0));
  writer.Close();
  EXPECT_EQ(writer.frames_written(), 3);
  EXPECT_EQ(writer.FramePath(2).filename(), "frame_000002.png");
  EXPECT_EQ(ReadPng(writer.FramePath(2)).At(0, 0)[0], 2);
}

TEST(ImageTest, DownscaleAveragesBlocks) {
  Image img(4, 2);
  for (int x = 0; x < 4; ++x) {
    for (int y = 0; y < 2; ++y) img.At(x, y)[0] = static_cast<std::uint8_t>(x < 2 ? 10 : 30);
  }
  const Image half = Downscale(img, 2);
  EXPECT_EQ(half.width, 2);
  EXPECT_EQ(half.height, 1);
  EXPECT_EQ(half.At(0, 0)[0], 10);
  EXPECT_EQ(half.At(1, 0)[0], 30);
}

}  // namespace
}  // namespace ddp::twin::render
