#pragma once

/// @file
/// Text on images through FreeType: a TrueType face (DejaVu Sans or Sans Mono of Debian's
/// fonts-dejavu-core), glyphs rasterised once per pixel size and alpha-blended into an Image.
/// Every label the twin draws (HUD, insets, contact sheets) goes through it.

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "twin/render/image.h"
#include "twin/render/overlay_frame.h"

namespace ddp::twin::render {

/// A font file is missing or FreeType cannot read it; the message names the path.
class FontUnavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The proportional face (labels): DejaVuSans.ttf of fonts-dejavu-core.
std::filesystem::path SansFontPath();
/// The fixed-width face (numbers that change every frame, so they do not jitter).
std::filesystem::path MonoFontPath();

/// Preflight of a run that renders: both faces open. Throws FontUnavailable naming the file.
void CheckFonts();

/// One face. Not copyable (it owns FreeType's library and face); not thread-safe, so each
/// renderer holds its own.
class Font final {
 public:
  /// Opens `file`; throws FontUnavailable ("font FILE: ...") when it is missing or unreadable.
  explicit Font(const std::filesystem::path& file);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// Pixel width of one line of UTF-8 text at pixel size px (the advance of every glyph).
  int Width(std::string_view text, int px);
  /// `text` if it is at most max_width pixels wide at px, else its longest beginning that
  /// fits with "…" after it (whole code points; "…" alone when nothing fits).
  std::string Fit(std::string_view text, int px, int max_width);
  /// Distance between baselines of two lines at pixel size px.
  int LineHeight(int px);
  /// Height of the ascender above the baseline at pixel size px.
  int Ascent(int px);

  /// Draws one line with the top of its line box at (x, y) (pixels from the top-left),
  /// each glyph's coverage blended at colour.a over what is there, clipped to the image.
  /// Returns the width drawn (as Width).
  int Draw(std::string_view text, int x, int y, int px, const Rgba& colour, Image* image);

 private:
  struct Glyph {
    int width = 0, rows = 0, left = 0, top = 0, advance = 0;
    std::vector<std::uint8_t> coverage;  ///< width × rows, 0..255
  };
  const Glyph& GlyphOf(char32_t code, int px);
  void SetSize(int px);

  struct Face;
  std::unique_ptr<Face> face_;
  int size_px_ = 0;
  std::map<std::pair<int, char32_t>, Glyph> cache_;  ///< (pixel size, code point)
};

/// The two faces a renderer draws with.
struct Fonts {
  Font sans{SansFontPath()};
  Font mono{MonoFontPath()};
};

}  // namespace ddp::twin::render
