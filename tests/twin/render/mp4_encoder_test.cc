#include "twin/render/mp4_encoder.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace ddp::twin::render {
namespace {

namespace fs = std::filesystem;

TEST(Mp4EncoderTest, FindsFfmpegWithLibx264) { EXPECT_FALSE(CheckFfmpeg().empty()); }

TEST(Mp4EncoderTest, RejectsOddSizesAndWrongFrames) {
  const fs::path dir = fs::path(::testing::TempDir()) / "mp4_encoder_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  EXPECT_THROW(Mp4Encoder(dir / "a.mp4", 641, 480), std::invalid_argument);
  Mp4Encoder enc(dir / "a.mp4", 64, 48);
  EXPECT_THROW(enc.Write(Image(32, 48)), std::invalid_argument);
  for (int k = 0; k < 5; ++k) enc.Write(Image(64, 48, 20 * k, 0, 0));
  enc.Close();
  EXPECT_EQ(enc.frames_written(), 5);
  EXPECT_GT(fs::file_size(dir / "a.mp4"), 0u);
}

TEST(Mp4EncoderTest, AnFfmpegThatCannotStartIsUnavailableAndLeavesNothing) {
  const fs::path dir = fs::path(::testing::TempDir()) / "mp4_encoder_test_missing";
  fs::remove_all(dir);
  fs::create_directories(dir);
  Mp4Options missing;
  missing.ffmpeg = dir / "no_ffmpeg";
  EXPECT_THROW(Mp4Encoder(dir / "a.mp4", 64, 48, missing), FfmpegUnavailable);
  EXPECT_TRUE(fs::is_empty(dir));  // neither the clip, its temporary nor the log
  fs::remove_all(dir);
}

TEST(Mp4EncoderTest, AFailingFfmpegIsAnErrorNotASignal) {
  const fs::path dir = fs::path(::testing::TempDir()) / "mp4_encoder_test_fail";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // ffmpeg starts, then rejects the preset and exits: writing to its pipe must not raise
  // SIGPIPE (which would end the process), and nothing is left behind
  Mp4Options bad;
  bad.preset = "no_such_preset";
  try {
    Mp4Encoder enc(dir / "a.mp4", 320, 240, bad);
    for (int k = 0; k < 200; ++k) enc.Write(Image(320, 240));
    enc.Close();
    FAIL() << "no error";
  } catch (const EncodeError& e) {
    EXPECT_NE(std::string(e.what()).find("a.mp4"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_THROW(Mp4Encoder("/nonexistent/dir/a.mp4", 320, 240), EncodeError);
}

}  // namespace
}  // namespace ddp::twin::render
