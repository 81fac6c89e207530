#include "twin/render/bitmap_font.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <set>
#include <string>
#include <utility>

#include "image_probe.h"

namespace ddp::twin::render {
namespace {

using Xy = std::pair<int, int>;

constexpr std::uint8_t kInk[3] = {250, 40, 10};

bool IsInk(const std::uint8_t* p) { return p[0] == 250 && p[1] == 40 && p[2] == 10; }

// text drawn at (x, y) on a w x h grey image
Image Drawn(std::string_view text, int x, int y, int scale, int w = 64, int h = 32) {
  Image image(w, h, 90, 90, 90);
  DrawText(text, x, y, scale, kInk, &image);
  return image;
}

TEST(BitmapFontTest, WidthIsSixPixelsPerCharacterLessTheLastGap) {
  EXPECT_EQ(TextWidth("", 3), 0);
  EXPECT_EQ(TextWidth("A", 1), 5);
  EXPECT_EQ(TextWidth("AB", 1), 11);
  EXPECT_EQ(TextWidth("AB", 2), 22);
  EXPECT_EQ(TextHeight(1), 7);
  EXPECT_EQ(TextHeight(3), 21);
}

TEST(BitmapFontTest, TextStaysInItsBoxAndFillsItsCorners) {
  for (const int scale : {1, 2, 3}) {
    // 'E' inks its whole left column and its top and bottom rows
    const Image image = Drawn("E", 4, 3, scale);
    const testing::Box ink = testing::BoxOf(image, IsInk);
    EXPECT_EQ(ink.x0, 4) << scale;
    EXPECT_EQ(ink.y0, 3) << scale;
    EXPECT_EQ(ink.x1, 4 + TextWidth("E", scale)) << scale;
    EXPECT_EQ(ink.y1, 3 + TextHeight(scale)) << scale;
    // every other pixel is as it was
    int other = 0;
    for (size_t i = 0; i < image.rgb.size(); i += 3) {
      other += !IsInk(&image.rgb[i]) && image.rgb[i] != 90;
    }
    EXPECT_EQ(other, 0) << scale;
  }
}

TEST(BitmapFontTest, ScaleMakesEachFontPixelASquare) {
  // 'L': the left column and the bottom row; at scale 3 each is 3 pixels thick
  const Image image = Drawn("L", 0, 0, 3);
  EXPECT_TRUE(IsInk(image.At(2, 0)));
  EXPECT_FALSE(IsInk(image.At(3, 0)));
  EXPECT_TRUE(IsInk(image.At(14, 18)));
  EXPECT_FALSE(IsInk(image.At(14, 17)));
  EXPECT_FALSE(IsInk(image.At(15, 20)));
}

TEST(BitmapFontTest, CharactersAdvanceSixPixelsAtScaleOne) {
  const Image image = Drawn("LL", 0, 0, 1);
  EXPECT_TRUE(IsInk(image.At(0, 0)));
  EXPECT_FALSE(IsInk(image.At(5, 0)));  // the gap
  EXPECT_TRUE(IsInk(image.At(6, 0)));   // the second L's column
  EXPECT_FALSE(IsInk(image.At(7, 0)));
}

TEST(BitmapFontTest, LowerCasePrintsAsUpperAndUnknownAsQuestionMark) {
  EXPECT_EQ(Drawn("speed 1.5", 1, 1, 1).rgb, Drawn("SPEED 1.5", 1, 1, 1).rgb);
  EXPECT_EQ(Drawn("~", 1, 1, 1).rgb, Drawn("?", 1, 1, 1).rgb);
  EXPECT_EQ(Drawn("\xc3\xa9", 1, 1, 1).rgb, Drawn("??", 1, 1, 1).rgb);  // bytes, not code points
  EXPECT_EQ(testing::BoxOf(Drawn(" ", 1, 1, 2), IsInk).count, 0);
}

TEST(BitmapFontTest, EveryCharacterOfTheFontHasItsOwnGlyph) {
  const std::string font = "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789.,:-_=+/%()<>#|?";
  std::set<std::string> glyphs;  // each glyph's pixels as bytes
  for (const char c : font) {
    const Image image = Drawn(std::string(1, c), 0, 0, 1, 5, 7);
    EXPECT_GT(testing::BoxOf(image, IsInk).count, 0) << c;
    EXPECT_TRUE(glyphs.insert(std::string(image.rgb.begin(), image.rgb.end())).second)
        << "'" << c << "' looks like another character";
  }
}

TEST(BitmapFontTest, TextIsClippedAtEveryBorder) {
  // 'L' one pixel over the left and top edges: its column is gone, its bottom row stays
  Image image = Drawn("L", -1, -1, 1, 8, 8);
  EXPECT_EQ(testing::BoxOf(image, IsInk).count, 4);
  EXPECT_TRUE(IsInk(image.At(0, 5)));
  EXPECT_TRUE(IsInk(image.At(3, 5)));
  // over the right and bottom edges: only the column's top pixels fit
  image = Drawn("L", 7, 5, 1, 8, 8);
  const testing::Box ink = testing::BoxOf(image, IsInk);
  EXPECT_EQ(ink.count, 3);
  EXPECT_EQ(ink.x0, 7);
  EXPECT_EQ(ink.y0, 5);
  // wholly outside: nothing drawn
  for (const auto& [x, y] : std::initializer_list<Xy>{{-60, 0}, {8, 0}, {0, -20}, {0, 8}}) {
    EXPECT_EQ(testing::BoxOf(Drawn("HELLO", x, y, 2, 8, 8), IsInk).count, 0) << x << "," << y;
  }
}

}  // namespace
}  // namespace ddp::twin::render
