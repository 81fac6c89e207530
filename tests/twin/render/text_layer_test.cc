#include "twin/render/text_layer.h"

#include <gtest/gtest.h>

#include <vector>

#include "image_probe.h"

namespace ddp::twin::render {
namespace {

TEST(TextLayerTest, TextIsAThirtySecondOfTheFrameHeightNeverUnderTenPixels) {
  EXPECT_EQ(TextPixels(120), 10);
  EXPECT_EQ(TextPixels(240), 10);
  EXPECT_EQ(TextPixels(480), 15);
  EXPECT_EQ(TextPixels(720), 22);
  EXPECT_EQ(TextPixels(1080), 33);
}

TEST(TextLayerTest, LabelsAreAlignedOnTheirXInTheirFace) {
  Fonts fonts;
  const auto ink = [&](const TextLabel& label) {
    Image image(300, 40, 0, 0, 0);
    DrawLabels({label}, &fonts, &image);
    return testing::BoxOf(image, [](const std::uint8_t* p) { return p[1] > 0; });
  };
  const Rgba green{0.0f, 1.0f, 0.0f, 1.0f};
  const testing::Box left = ink({"12.5", 150, 5, 16, green, Align::kLeft, true});
  const testing::Box right = ink({"12.5", 150, 5, 16, green, Align::kRight, true});
  const testing::Box centre = ink({"12.5", 150, 5, 16, green, Align::kCentre, true});
  ASSERT_GT(left.count, 0);
  EXPECT_GE(left.x0, 150);
  EXPECT_LE(right.x1, 151);
  EXPECT_LT(centre.x0, 150);
  EXPECT_GT(centre.x1, 150);
  // the mono face: every digit advances alike, unlike the proportional one
  EXPECT_EQ(fonts.mono.Width("1111", 16), fonts.mono.Width("8888", 16));
  EXPECT_NE(fonts.sans.Width("iiii", 16), fonts.sans.Width("WWWW", 16));
}

}  // namespace
}  // namespace ddp::twin::render
