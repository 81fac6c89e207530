#include "twin/render/contact_sheet.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>

#include "twin/render/png_io.h"
#include "twin/render/text.h"
#include "twin/render/text_layer.h"

namespace ddp::twin::render {
namespace {

namespace fs = std::filesystem;

SheetFrame Frame(double t, std::uint8_t shade, const std::string& label = "") {
  return {Image(640, 480, shade, shade, shade), t, label};
}

// pixels of text inside a rectangle: lighter than the sheet's background (28), anti-aliased
int InkPixels(const Image& img, int x0, int y0, int x1, int y1) {
  int n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += img.At(x, y)[0] > 120;
  }
  return n;
}

// the caption strip under a tile h pixels tall: a line of the tile's text size and a margin
int Strip(int h) {
  Font font(SansFontPath());
  return font.LineHeight(TextPixels(h)) + TextPixels(h) / 2;
}

TEST(ContactSheetTest, TilesFramesWithTimeLabels) {
  const std::vector<SheetFrame> frames = {Frame(0.0, 50, "start"), Frame(4.3, 100, "reveal"),
                                          Frame(5.1, 150), Frame(9.0, 200, "end"), Frame(9.5, 250)};
  const Image sheet = ComposeContactSheet(frames);  // 4 columns, half size
  EXPECT_EQ(sheet.width, 6 + 4 * (320 + 6));
  EXPECT_EQ(sheet.height, 6 + 2 * (240 + Strip(240) + 6));
  // tile 2 (row 0, column 1) holds frame 1's pixels, row 1 column 0 holds frame 4's
  EXPECT_EQ(sheet.At(6 + 326 + 10, 6 + 10)[0], 100);
  EXPECT_EQ(sheet.At(6 + 10, 6 + 240 + Strip(240) + 6 + 10)[0], 250);
  // each caption strip has text in it
  EXPECT_GT(InkPixels(sheet, 6, 6 + 240, 6 + 320, 6 + 240 + Strip(240)), 50);
}

TEST(ContactSheetTest, ComparisonSheetHasOneRowPerTitle) {
  std::vector<SheetRow> rows;
  for (const char* planner : {"multi", "conservative", "most_likely"}) {
    rows.push_back({planner, {Frame(0.0, 60), Frame(4.5, 120), Frame(9.0, 180)}});
  }
  SheetOptions o;
  o.downscale = 4;
  const Image sheet = ComposeComparisonSheet(rows, o);
  Font font(SansFontPath());
  const int title = font.Width("conservative", TextPixels(120));  // the longest title
  EXPECT_EQ(sheet.width, 6 + title + 6 + 3 * (160 + 6));
  EXPECT_EQ(sheet.height, 6 + 3 * (120 + Strip(120) + 6));
  EXPECT_GT(InkPixels(sheet, 0, 0, 6 + title, sheet.height), 100);  // the titles
}

TEST(ContactSheetTest, RejectsNoFramesAndMixedSizes) {
  EXPECT_THROW(ComposeContactSheet({}), std::invalid_argument);
  std::vector<SheetFrame> mixed = {Frame(0.0, 0), {Image(320, 240), 1.0, ""}};
  EXPECT_THROW(ComposeContactSheet(mixed), std::invalid_argument);
  EXPECT_THROW(ComposeComparisonSheet({{"a", {}}}), std::invalid_argument);
}

TEST(ContactSheetTest, SheetIsAValidPngOfItsSize) {
  const fs::path file = fs::path(::testing::TempDir()) / "contact_sheet_test.png";
  const Image sheet = ComposeContactSheet({Frame(0.0, 10), Frame(1.0, 90)});
  WritePng(file, sheet);
  const Image back = ReadPng(file);
  EXPECT_EQ(back.width, sheet.width);
  EXPECT_EQ(back.height, sheet.height);
  EXPECT_TRUE(back.rgb == sheet.rgb);
}

}  // namespace
}  // namespace ddp::twin::render
