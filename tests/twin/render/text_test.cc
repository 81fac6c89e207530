#include "twin/render/text.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "image_probe.h"

namespace ddp::twin::render {
namespace {

TEST(TextTest, AStringRendersInkInsideItsBoxAndWidthGrowsWithSize) {
  Font font(SansFontPath());
  Image image(400, 100, 0, 0, 0);
  const int w = font.Draw("Delayed t_d 1.25 s", 10, 20, 16, {1.0f, 1.0f, 1.0f, 1.0f}, &image);
  EXPECT_EQ(w, font.Width("Delayed t_d 1.25 s", 16));
  const testing::Box ink = testing::BoxOf(image, [](const std::uint8_t* p) { return p[0] > 0; });
  ASSERT_GT(ink.count, 100);
  EXPECT_GE(ink.x0, 10);
  EXPECT_LE(ink.x1, 10 + w + 1);
  EXPECT_GE(ink.y0, 20);
  EXPECT_LE(ink.y1, 20 + font.LineHeight(16) + 1);
  // anti-aliased: partial coverage, not only on/off pixels
  const testing::Box grey =
      testing::BoxOf(image, [](const std::uint8_t* p) { return p[0] > 0 && p[0] < 255; });
  EXPECT_GT(grey.count, 20);
  EXPECT_LT(font.Width("abc", 10), font.Width("abc", 20));
  EXPECT_LT(font.LineHeight(10), font.LineHeight(20));
  EXPECT_EQ(font.Width("", 20), 0);
}

TEST(TextTest, AlphaBlendsOverTheImageAndClipsAtItsBorders) {
  Font font(MonoFontPath());
  Image image(40, 20, 100, 100, 100);
  font.Draw("WWWWWWWWWW", -15, -5, 30, {0.0f, 0.0f, 0.0f, 0.5f}, &image);  // off every edge
  int darkest = 255;
  for (size_t i = 0; i < image.rgb.size(); ++i) darkest = std::min<int>(darkest, image.rgb[i]);
  EXPECT_EQ(darkest, 50);  // full coverage at half alpha: half way to black
}

TEST(TextTest, NonAsciiAndMalformedUtf8Draw) {
  Font font(SansFontPath());
  EXPECT_GT(font.Width("1280×720 ≤ 15 %", 14), font.Width("1280 720 15 %", 14));
  EXPECT_GT(font.Width("\xff\xfe", 14), 0);  // replaced, not read past the end
  EXPECT_GT(font.Width("\xe2\x89", 14), 0);  // a truncated sequence
}

TEST(TextTest, FitCutsLongTextWithAnEllipsisToTheWidthGiven) {
  Font font(SansFontPath());
  const std::string name = "ped=walks_on,oncoming=waits_behind,parked=parked";
  EXPECT_EQ(font.Fit("short", 14, 200), "short");
  const std::string cut = font.Fit(name, 14, 120);
  EXPECT_LE(font.Width(cut, 14), 120);
  EXPECT_GT(font.Width(cut, 14), 90);  // as much as fits
  EXPECT_EQ(cut.substr(cut.size() - 3), "\u2026");
  EXPECT_EQ(name.rfind(cut.substr(0, cut.size() - 3), 0), 0U);  // a beginning of the name
  EXPECT_EQ(font.Fit(name, 14, 1), "\u2026");
}

TEST(TextTest, AMissingFontIsAnErrorNamingItsPath) {
  try {
    Font font("/nonexistent/DejaVuSans.ttf");
    FAIL() << "no error";
  } catch (const FontUnavailable& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("/nonexistent/DejaVuSans.ttf"));
  }
  EXPECT_THROW(Font(std::filesystem::path(__FILE__)), FontUnavailable);  // not a font
  EXPECT_NO_THROW(CheckFonts());
}

}  // namespace
}  // namespace ddp::twin::render
