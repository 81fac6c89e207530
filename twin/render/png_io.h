#pragma once

/// @file
/// PNG files (libpng): whole images in and out, and a frame sink writing numbered PNGs.

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "twin/render/frame_sink.h"
#include "twin/render/image.h"

namespace ddp::twin::render {

/// A PNG could not be read or written; the message names the file.
class PngError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes an 8-bit RGB PNG: to a temporary file beside `path`, renamed on success.
void WritePng(const std::filesystem::path& path, const Image& image);

/// Reads any PNG libpng reads, converted to 8-bit RGB.
Image ReadPng(const std::filesystem::path& path);

/// Writes frame_000000.png, frame_000001.png, ... into a directory (created if missing).
class PngFrameWriter final : public FrameSink {
 public:
  explicit PngFrameWriter(std::filesystem::path directory);
  void Write(const Image& frame) override;
  void Close() override {}
  /// The file frame k is written to.
  std::filesystem::path FramePath(std::int64_t k) const;
  std::int64_t frames_written() const { return count_; }

 private:
  std::filesystem::path directory_;
  std::int64_t count_ = 0;
};

}  // namespace ddp::twin::render
