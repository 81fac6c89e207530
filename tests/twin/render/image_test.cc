#include "twin/render/image.h"

#include <gtest/gtest.h>

#include <initializer_list>
#include <stdexcept>
#include <utility>

namespace ddp::twin::render {
namespace {

using Xy = std::pair<int, int>;

// an image whose pixel (x, y) is (x, y, 7): where each pixel came from reads off its colour
Image Ramp(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.At(x, y);
      p[0] = static_cast<std::uint8_t>(x);
      p[1] = static_cast<std::uint8_t>(y);
      p[2] = 7;
    }
  }
  return image;
}

TEST(ImageTest, AFilledImageHasItsSizeAndColourEverywhere) {
  const Image image(5, 3, 10, 20, 30);
  ASSERT_EQ(image.rgb.size(), 3u * 5 * 3);
  for (size_t i = 0; i < image.rgb.size(); i += 3) {
    EXPECT_EQ(image.rgb[i], 10);
    EXPECT_EQ(image.rgb[i + 1], 20);
    EXPECT_EQ(image.rgb[i + 2], 30);
  }
  EXPECT_TRUE(Image().rgb.empty());
}

TEST(ImageTest, PixelsAreRowMajorFromTheTopLeft) {
  Image image(4, 3);
  image.At(1, 0)[0] = 1;  // second pixel of the first row
  image.At(0, 1)[1] = 2;  // first pixel of the second row
  image.At(3, 2)[2] = 3;  // the last byte
  EXPECT_EQ(image.rgb[3], 1);
  EXPECT_EQ(image.rgb[3 * 4 + 1], 2);
  EXPECT_EQ(image.rgb.back(), 3);
}

TEST(ImageTest, BlitCopiesAtItsOffsetAndNothingElse) {
  Image dst(10, 8, 200, 200, 200);
  Blit(Ramp(3, 2), 4, 5, &dst);
  for (int y = 0; y < dst.height; ++y) {
    for (int x = 0; x < dst.width; ++x) {
      const std::uint8_t* p = dst.At(x, y);
      const bool inside = x >= 4 && x < 7 && y >= 5 && y < 7;
      if (inside) {
        EXPECT_EQ(p[0], x - 4) << x << "," << y;
        EXPECT_EQ(p[1], y - 5) << x << "," << y;
        EXPECT_EQ(p[2], 7);
      } else {
        EXPECT_EQ(p[0], 200) << x << "," << y;
      }
    }
  }
}

TEST(ImageTest, BlitClipsAtEveryBorder) {
  const Image src = Ramp(4, 4);
  // over the top-left corner: src's (2, 3) lands on dst's (0, 0)
  Image dst(6, 6, 200, 200, 200);
  Blit(src, -2, -3, &dst);
  EXPECT_EQ(dst.At(0, 0)[0], 2);
  EXPECT_EQ(dst.At(0, 0)[1], 3);
  EXPECT_EQ(dst.At(1, 0)[0], 3);
  EXPECT_EQ(dst.At(2, 0)[0], 200);
  EXPECT_EQ(dst.At(0, 1)[0], 200);
  // over the bottom-right corner: only src's top-left 2 x 1 fits
  dst = Image(6, 6, 200, 200, 200);
  Blit(src, 4, 5, &dst);
  EXPECT_EQ(dst.At(4, 5)[0], 0);
  EXPECT_EQ(dst.At(5, 5)[0], 1);
  EXPECT_EQ(dst.At(5, 5)[1], 0);
  EXPECT_EQ(dst.At(3, 5)[0], 200);
  EXPECT_EQ(dst.At(4, 4)[0], 200);
  // wholly outside, on each side: nothing changes
  for (const auto& [x, y] : std::initializer_list<Xy>{{-4, 0}, {6, 0}, {0, -4}, {0, 6}}) {
    Image untouched(6, 6, 200, 200, 200);
    Blit(src, x, y, &untouched);
    EXPECT_EQ(untouched.rgb, Image(6, 6, 200, 200, 200).rgb) << x << "," << y;
  }
}

TEST(ImageTest, DownscaleAveragesEachBoxRoundingHalfUp) {
  Image src(4, 2);
  // the left box holds 0, 1, 1, 1 (mean 0.75 -> 1), the right one 0, 0, 1, 1 (0.5 -> 1)
  for (const auto& [x, y] : std::initializer_list<Xy>{{1, 0}, {0, 1}, {1, 1}, {3, 0}, {3, 1}})
    src.At(x, y)[0] = 1;
  src.At(2, 0)[1] = 255;  // one channel alone: 255 / 4 -> 64
  const Image out = Downscale(src, 2);
  ASSERT_EQ(out.width, 2);
  ASSERT_EQ(out.height, 1);
  EXPECT_EQ(out.At(0, 0)[0], 1);
  EXPECT_EQ(out.At(1, 0)[0], 1);
  EXPECT_EQ(out.At(0, 0)[1], 0);
  EXPECT_EQ(out.At(1, 0)[1], 64);
}

TEST(ImageTest, DownscaleDropsTheRemainderAndFactorOneCopies) {
  const Image src = Ramp(7, 5);
  const Image out = Downscale(src, 3);
  EXPECT_EQ(out.width, 2);
  EXPECT_EQ(out.height, 1);
  EXPECT_EQ(out.At(1, 0)[0], 4);  // the mean of columns 3, 4, 5; column 6 is dropped
  EXPECT_EQ(out.At(1, 0)[1], 1);  // of rows 0, 1, 2
  EXPECT_EQ(Downscale(src, 1).rgb, src.rgb);
  EXPECT_THROW(Downscale(src, 0), std::invalid_argument);
}

}  // namespace
}  // namespace ddp::twin::render
