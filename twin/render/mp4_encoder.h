#pragma once

/// @file
/// H.264 MP4 through the ffmpeg command-line tool: raw rgb24 frames on its stdin, libx264
/// (veryfast, crf 23, yuv420p, +faststart), started with an argument vector, never a shell
/// (twin/render/subprocess.h). The encoder runs in its own process, so it uses
/// the other core; writing a frame to the pipe costs about 0.3 ms (rendering.md), which is
/// why linking libavcodec would buy nothing measurable.

#include <sys/types.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "twin/render/frame_sink.h"

namespace ddp::twin::render {

/// ffmpeg is missing, cannot run, or lacks libx264; one line saying which.
class FfmpegUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Encoding failed (ffmpeg exited non-zero or the pipe broke); the message has ffmpeg's
/// last line of error output.
class EncodeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Finds ffmpeg on PATH and checks that it has the libx264 encoder: its path on success,
/// FfmpegUnavailable otherwise. Call before a run so a missing ffmpeg costs no simulation.
std::filesystem::path CheckFfmpeg();

/// Encoder settings (defaults from rendering.md: a 10 s 640×480 clip is 0.2–0.4 MB).
struct Mp4Options {
  double fps = 30.0;
  int crf = 23;
  std::string preset = "veryfast";
  /// ffmpeg to run; empty: CheckFfmpeg's.
  std::filesystem::path ffmpeg;
};

/// ffmpeg's output arguments for an MP4 of these settings at `file`: no audio, libx264 at
/// options.preset and options.crf, yuv420p, +faststart (every MP4 the twin writes).
std::vector<std::string> X264OutputArgs(const Mp4Options& options,
                                        const std::filesystem::path& file);

/// Encodes frames of one size into an MP4. ffmpeg writes a temporary file beside the target
/// (".<name>.tmp-<pid>-<n>"), which Close renames to the target once ffmpeg succeeded; an
/// encoder destroyed without Close stops ffmpeg and removes the temporary file.
class Mp4Encoder final : public FrameSink {
 public:
  /// Starts ffmpeg. Throws std::invalid_argument for an odd or non-positive size (4:2:0
  /// needs even sizes), EncodeError when the target's directory does not exist,
  /// FfmpegUnavailable when ffmpeg cannot be started.
  Mp4Encoder(std::filesystem::path target, int width, int height, const Mp4Options& options = {});
  ~Mp4Encoder() override;
  Mp4Encoder(const Mp4Encoder&) = delete;
  Mp4Encoder& operator=(const Mp4Encoder&) = delete;

  /// Writes one frame to ffmpeg (blocks while ffmpeg's pipe is full). Throws EncodeError.
  void Write(const Image& frame) override;
  /// Ends the stream, waits for ffmpeg and renames the file into place. Throws EncodeError.
  void Close() override;

  std::int64_t frames_written() const { return frames_; }
  const std::filesystem::path& target() const { return target_; }

 private:
  void Abandon();
  std::string LastErrorLine() const;

  std::filesystem::path target_, temp_, log_;
  int width_, height_;
  int pipe_ = -1;
  pid_t pid_ = -1;
  std::int64_t frames_ = 0;
};

}  // namespace ddp::twin::render
