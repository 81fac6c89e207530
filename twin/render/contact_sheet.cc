#include "twin/render/contact_sheet.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "twin/render/text.h"
#include "twin/render/text_layer.h"

namespace ddp::twin::render {
namespace {

constexpr std::uint8_t kBackground = 28;
constexpr Rgba kText{0.92f, 0.92f, 0.92f, 1.0f};

struct Tile {
  int width, height, px, strip;
};

Tile TileOf(const std::vector<const SheetFrame*>& frames, const SheetOptions& o, Font* font) {
  if (frames.empty()) throw std::invalid_argument("contact sheet: no frames");
  if (o.downscale < 1 || o.columns < 1 || o.gap < 0) {
    throw std::invalid_argument("contact sheet: downscale and columns must be >= 1, gap >= 0");
  }
  const Image& first = frames.front()->image;
  for (const SheetFrame* f : frames) {
    if (f->image.width != first.width || f->image.height != first.height) {
      throw std::invalid_argument("contact sheet: frames differ in size");
    }
  }
  Tile t;
  t.width = first.width / o.downscale;
  t.height = first.height / o.downscale;
  t.px = TextPixels(t.height);  // as a frame of the tile's height labels itself
  t.strip = font->LineHeight(t.px) + t.px / 2;
  return t;
}

std::string Caption(const SheetFrame& f) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "t=%.2fs", f.time_s);
  return f.label.empty() ? std::string(buf) : std::string(buf) + " " + f.label;
}

// the tile and its caption strip below, top-left corner at (x, y)
void PlaceTile(const SheetFrame& f, const Tile& t, int downscale, int x, int y, Font* font,
               Image* sheet) {
  Blit(Downscale(f.image, downscale), x, y, sheet);
  font->Draw(Caption(f), x + t.px / 4, y + t.height + t.px / 4, t.px, kText, sheet);
}

}  // namespace

Image ComposeContactSheet(const std::vector<SheetFrame>& frames, const SheetOptions& o) {
  std::vector<const SheetFrame*> all;
  for (const SheetFrame& f : frames) all.push_back(&f);
  Font font(SansFontPath());
  const Tile t = TileOf(all, o, &font);
  const int n = static_cast<int>(frames.size());
  const int cols = std::min(o.columns, n), rows = (n + cols - 1) / cols;
  Image sheet(o.gap + cols * (t.width + o.gap), o.gap + rows * (t.height + t.strip + o.gap),
              kBackground, kBackground, kBackground);
  for (int i = 0; i < n; ++i) {
    PlaceTile(frames[i], t, o.downscale, o.gap + (i % cols) * (t.width + o.gap),
              o.gap + (i / cols) * (t.height + t.strip + o.gap), &font, &sheet);
  }
  return sheet;
}

Image ComposeComparisonSheet(const std::vector<SheetRow>& rows, const SheetOptions& o) {
  std::vector<const SheetFrame*> all;
  size_t cols = 0;
  for (const SheetRow& r : rows) {
    for (const SheetFrame& f : r.frames) all.push_back(&f);
    cols = std::max(cols, r.frames.size());
  }
  Font font(SansFontPath());
  const Tile t = TileOf(all, o, &font);
  int title_width = 0;
  for (const SheetRow& r : rows) title_width = std::max(title_width, font.Width(r.title, t.px));
  const int left = o.gap + title_width + (title_width > 0 ? o.gap : 0);
  Image sheet(left + static_cast<int>(cols) * (t.width + o.gap),
              o.gap + static_cast<int>(rows.size()) * (t.height + t.strip + o.gap), kBackground,
              kBackground, kBackground);
  for (size_t r = 0; r < rows.size(); ++r) {
    const int y = o.gap + static_cast<int>(r) * (t.height + t.strip + o.gap);
    font.Draw(rows[r].title, o.gap, y + (t.height - font.LineHeight(t.px)) / 2, t.px, kText, &sheet);
    for (size_t c = 0; c < rows[r].frames.size(); ++c) {
      PlaceTile(rows[r].frames[c], t, o.downscale, left + static_cast<int>(c) * (t.width + o.gap),
                y, &font, &sheet);
    }
  }
  return sheet;
}

}  // namespace ddp::twin::render
