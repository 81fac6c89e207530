#include "twin/render/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <cmath>
#include <string>

namespace ddp::twin::render {
namespace {

// fonts-dejavu-core's files (scripts/install-deps.sh installs the package)
constexpr const char* kFontDir = "/usr/share/fonts/truetype/dejavu";

// the next code point of UTF-8 text at *i (advanced past it); malformed bytes read as '?'
char32_t NextCodePoint(std::string_view s, size_t* i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(*i);
  int extra = 0;
  char32_t code = c;
  if (c >= 0xF0 && c < 0xF8) {
    extra = 3;
    code = c & 0x07U;
  } else if (c >= 0xE0) {
    extra = c < 0xF0 ? 2 : 0;
    code = c & 0x0FU;
  } else if (c >= 0xC0) {
    extra = 1;
    code = c & 0x1FU;
  } else if (c >= 0x80) {
    ++*i;
    return U'?';
  }
  ++*i;
  if (c >= 0xF8) return U'?';
  for (int k = 0; k < extra; ++k, ++*i) {
    if (*i >= s.size() || (byte(*i) & 0xC0U) != 0x80U) return U'?';
    code = (code << 6U) | (byte(*i) & 0x3FU);
  }
  return code;
}

}  // namespace

std::filesystem::path SansFontPath() { return std::filesystem::path(kFontDir) / "DejaVuSans.ttf"; }
std::filesystem::path MonoFontPath() {
  return std::filesystem::path(kFontDir) / "DejaVuSansMono.ttf";
}

void CheckFonts() {
  for (const std::filesystem::path& file : {SansFontPath(), MonoFontPath()}) Font{file};
}

struct Font::Face {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Face() {
    if (face != nullptr) FT_Done_Face(face);
    if (library != nullptr) FT_Done_FreeType(library);
  }
};

Font::Font(const std::filesystem::path& file) : face_(std::make_unique<Face>()) {
  const std::string where = "font " + file.string() + ": ";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    throw FontUnavailable(where + "no such file (install fonts-dejavu-core)");
  }
  if (FT_Init_FreeType(&face_->library) != 0) {
    throw FontUnavailable(where + "FreeType does not start");
  }
  if (FT_New_Face(face_->library, file.c_str(), 0, &face_->face) != 0) {
    throw FontUnavailable(where + "FreeType cannot read it as a font");
  }
  if (FT_IS_SCALABLE(face_->face) == 0) throw FontUnavailable(where + "not a scalable font");
}

Font::~Font() = default;

void Font::SetSize(int px) {
  if (px == size_px_) return;
  if (FT_Set_Pixel_Sizes(face_->face, 0, static_cast<FT_UInt>(std::max(1, px))) != 0) {
    throw FontUnavailable("font " + std::string(face_->face->family_name) + ": no size " +
                          std::to_string(px) + " px");
  }
  size_px_ = px;
}

const Font::Glyph& Font::GlyphOf(char32_t code, int px) {
  const auto key = std::make_pair(px, code);
  const auto found = cache_.find(key);
  if (found != cache_.end()) return found->second;
  SetSize(px);
  Glyph g;
  // a code point the face lacks renders as its .notdef box, as any text renderer does
  if (FT_Load_Char(face_->face, code, FT_LOAD_RENDER) == 0) {
    const FT_GlyphSlot slot = face_->face->glyph;
    const FT_Bitmap& bm = slot->bitmap;
    g.width = static_cast<int>(bm.width);
    g.rows = static_cast<int>(bm.rows);
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.advance = static_cast<int>(slot->advance.x >> 6);
    g.coverage.resize(static_cast<size_t>(g.width) * g.rows);
    for (int r = 0; r < g.rows; ++r) {
      std::copy_n(bm.buffer + static_cast<std::ptrdiff_t>(r) * bm.pitch, g.width,
                  g.coverage.data() + static_cast<size_t>(r) * g.width);
    }
  }
  return cache_.emplace(key, std::move(g)).first->second;
}

int Font::LineHeight(int px) {
  SetSize(px);
  return static_cast<int>(face_->face->size->metrics.height >> 6);
}

int Font::Ascent(int px) {
  SetSize(px);
  return static_cast<int>(face_->face->size->metrics.ascender >> 6);
}

int Font::Width(std::string_view text, int px) {
  int w = 0;
  for (size_t i = 0; i < text.size();) w += GlyphOf(NextCodePoint(text, &i), px).advance;
  return w;
}

std::string Font::Fit(std::string_view text, int px, int max_width) {
  if (Width(text, px) <= max_width) return std::string(text);
  const std::string_view ellipsis = "\u2026";
  const int room = max_width - Width(ellipsis, px);
  int w = 0;
  size_t end = 0;
  for (size_t i = 0; i < text.size();) {
    w += GlyphOf(NextCodePoint(text, &i), px).advance;
    if (w > room) break;
    end = i;
  }
  return std::string(text.substr(0, end)) + std::string(ellipsis);
}

int Font::Draw(std::string_view text, int x, int y, int px, const Rgba& colour, Image* image) {
  const int baseline = y + Ascent(px);
  const std::uint8_t ink[3] = {static_cast<std::uint8_t>(std::lround(255.0f * colour.r)),
                               static_cast<std::uint8_t>(std::lround(255.0f * colour.g)),
                               static_cast<std::uint8_t>(std::lround(255.0f * colour.b))};
  int pen = x;
  for (size_t i = 0; i < text.size();) {
    const Glyph& g = GlyphOf(NextCodePoint(text, &i), px);
    const int x0 = pen + g.left, y0 = baseline - g.top;
    for (int r = std::max(0, -y0); r < g.rows && y0 + r < image->height; ++r) {
      for (int c = std::max(0, -x0); c < g.width && x0 + c < image->width; ++c) {
        const float a = colour.a * static_cast<float>(g.coverage[r * g.width + c]) / 255.0f;
        if (a <= 0.0f) continue;
        std::uint8_t* p = image->At(x0 + c, y0 + r);
        for (int k = 0; k < 3; ++k) {
          p[k] = static_cast<std::uint8_t>(std::lround(a * ink[k] + (1.0f - a) * p[k]));
        }
      }
    }
    pen += g.advance;
  }
  return pen - x;
}

}  // namespace ddp::twin::render
