#include "twin/render/png_io.h"

#include <png.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <memory>
#include <system_error>

namespace ddp::twin::render {
namespace {

std::filesystem::path TempBeside(const std::filesystem::path& path) {
  static std::atomic<int> counter{0};
  return path.parent_path() / ("." + path.filename().string() + ".tmp-" + std::to_string(getpid()) +
                               "-" + std::to_string(counter++));
}

struct PngImageFree {
  void operator()(png_image* image) const {
    png_image_free(image);
    delete image;
  }
};

}  // namespace

void WritePng(const std::filesystem::path& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != 3 * static_cast<size_t>(image.width) * image.height) {
    throw PngError(path.string() + ": not a valid RGB image to write");
  }
  std::unique_ptr<png_image, PngImageFree> png(new png_image);
  std::memset(png.get(), 0, sizeof(png_image));
  png->version = PNG_IMAGE_VERSION;
  png->width = static_cast<png_uint_32>(image.width);
  png->height = static_cast<png_uint_32>(image.height);
  png->format = PNG_FORMAT_RGB;
  const std::filesystem::path temp = TempBeside(path);
  if (png_image_write_to_file(png.get(), temp.c_str(), 0, image.rgb.data(), 0, nullptr) == 0) {
    std::error_code ec;
    std::filesystem::remove(temp, ec);
    throw PngError(path.string() + ": " + png->message);
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::filesystem::remove(temp, ec);
    throw PngError(path.string() + ": cannot rename the written file into place");
  }
}

Image ReadPng(const std::filesystem::path& path) {
  std::unique_ptr<png_image, PngImageFree> png(new png_image);
  std::memset(png.get(), 0, sizeof(png_image));
  png->version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(png.get(), path.c_str()) == 0) {
    throw PngError(path.string() + ": " + png->message);
  }
  png->format = PNG_FORMAT_RGB;
  Image image(static_cast<int>(png->width), static_cast<int>(png->height));
  if (png_image_finish_read(png.get(), nullptr, image.rgb.data(), 0, nullptr) == 0) {
    throw PngError(path.string() + ": " + png->message);
  }
  return image;
}

PngFrameWriter::PngFrameWriter(std::filesystem::path directory) : directory_(std::move(directory)) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec || !std::filesystem::is_directory(directory_)) {
    throw PngError(directory_.string() + ": cannot create the frame directory");
  }
}

std::filesystem::path PngFrameWriter::FramePath(std::int64_t k) const {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06lld.png", static_cast<long long>(k));
  return directory_ / name;
}

void PngFrameWriter::Write(const Image& frame) { WritePng(FramePath(count_++), frame); }

}  // namespace ddp::twin::render
