#include "twin/render/inset_figure.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <vector>

namespace ddp::twin::render {
namespace {

std::vector<double> Ramp(int n, double step) {
  std::vector<double> v(n);
  for (int i = 0; i < n; ++i) v[i] = step * i;
  return v;
}

TEST(InsetFigureTest, ANewFigureHasNoLinesAndTheInsetsStyle) {
  const std::unique_ptr<mjvFigure> f = MakeInsetFigure();
  for (int i = 0; i < mjMAXLINE; ++i) ASSERT_EQ(f->linepnt[i], 0) << i;
  EXPECT_EQ(f->flg_legend, 0);
  // no text of MuJoCo's and no background of the figure's: InsetFrame draws both
  EXPECT_EQ(f->flg_ticklabel[0], 0);
  EXPECT_EQ(f->flg_ticklabel[1], 0);
  EXPECT_EQ(f->figurergba[3], 0.0f);
  EXPECT_GT(f->panergba[3], 0.0f);
  EXPECT_LT(f->panergba[3], 1.0f);
  for (int c = 0; c < 3; ++c) EXPECT_GT(f->textrgb[c], 0.9f) << c;
}

TEST(InsetFigureTest, AddLineTakesTheNextFreeSlotWithItsPointsAndColour) {
  const std::unique_ptr<mjvFigure> f = MakeInsetFigure();
  EXPECT_EQ(AddLine({0.0, 1.0, 2.0}, {5.0, 6.0, 7.5}, {0.2f, 0.4f, 0.6f, 1.0f}, f.get()), 0);
  EXPECT_EQ(AddLine({0.0, 1.0}, {1.0, 1.0}, {1.0f, 0.0f, 0.0f, 1.0f}, f.get()), 1);
  EXPECT_EQ(f->linepnt[0], 3);
  EXPECT_FLOAT_EQ(f->linedata[0][4], 2.0f);  // point 2: x
  EXPECT_FLOAT_EQ(f->linedata[0][5], 7.5f);  // point 2: y
  EXPECT_FLOAT_EQ(f->linergb[0][0], 0.2f);
  EXPECT_FLOAT_EQ(f->linergb[0][2], 0.6f);
  EXPECT_FLOAT_EQ(f->linergb[1][0], 1.0f);
  // a freed slot is reused before later ones
  f->linepnt[0] = 0;
  EXPECT_EQ(AddLine({0.0, 1.0}, {2.0, 2.0}, {}, f.get()), 0);
  EXPECT_EQ(f->linepnt[0], 2);
}

TEST(InsetFigureTest, TooFewPointsOrAFullFigureAddNoLine) {
  const std::unique_ptr<mjvFigure> f = MakeInsetFigure();
  EXPECT_EQ(AddLine({}, {}, {}, f.get()), -1);
  EXPECT_EQ(AddLine({1.0}, {1.0}, {}, f.get()), -1);
  EXPECT_EQ(AddLine({1.0, 2.0, 3.0}, {1.0}, {}, f.get()), -1);  // pairs count, not x alone
  EXPECT_EQ(f->linepnt[0], 0);
  for (int i = 0; i < mjMAXLINE; ++i) ASSERT_EQ(AddLine({0.0, 1.0}, {0.0, 1.0}, {}, f.get()), i);
  EXPECT_EQ(AddLine({0.0, 1.0}, {0.0, 1.0}, {}, f.get()), -1);
}

TEST(InsetFigureTest, ALongLineIsThinnedEvenlyKeepingBothEnds) {
  const std::unique_ptr<mjvFigure> f = MakeInsetFigure();
  const int n = 3 * mjMAXLINEPNT + 7;
  const std::vector<double> x = Ramp(n, 0.5), y = Ramp(n, -2.0);
  ASSERT_EQ(AddLine(x, y, {}, f.get()), 0);
  const int m = f->linepnt[0];
  ASSERT_EQ(m, mjMAXLINEPNT);
  const float* d = f->linedata[0];
  EXPECT_FLOAT_EQ(d[0], 0.0f);
  EXPECT_FLOAT_EQ(d[2 * (m - 1)], static_cast<float>(x.back()));
  EXPECT_FLOAT_EQ(d[2 * (m - 1) + 1], static_cast<float>(y.back()));
  // evenly: consecutive kept samples are 3 or 4 input samples apart, x and y of one sample
  for (int j = 1; j < m; ++j) {
    const double gap = (d[2 * j] - d[2 * (j - 1)]) / 0.5;
    EXPECT_GE(gap, 3.0 - 1e-3) << j;
    EXPECT_LE(gap, 4.0 + 1e-3) << j;
    EXPECT_FLOAT_EQ(d[2 * j + 1], -4.0f * d[2 * j]) << j;
  }
}

TEST(InsetFigureTest, ClearLinesDropsTheLinesAndKeepsTheStyle) {
  const std::unique_ptr<mjvFigure> f = MakeInsetFigure();
  std::strcpy(f->title, "speed");
  AddLine({0.0, 1.0}, {0.0, 1.0}, {}, f.get());
  AddLine({0.0, 1.0}, {0.0, 1.0}, {}, f.get());
  std::strcpy(f->linename[1], "branch");
  ClearLines(f.get());
  EXPECT_EQ(f->linepnt[0], 0);
  EXPECT_EQ(f->linepnt[1], 0);
  EXPECT_STREQ(f->linename[1], "");
  EXPECT_STREQ(f->title, "speed");
  EXPECT_FLOAT_EQ(f->linewidth, MakeInsetFigure()->linewidth);
}

TEST(InsetFigureTest, AxesMapDataToPixelsLinearly) {
  auto figure = std::make_unique<mjvFigure>();  // about 830 KB: not on the stack
  mjvFigure& f = *figure;
  f.xaxispixel[0] = 10;
  f.xaxispixel[1] = 110;
  f.yaxispixel[0] = 200;
  f.yaxispixel[1] = 50;  // a y axis that runs downward in pixels
  f.xaxisdata[0] = 0.0f;
  f.xaxisdata[1] = 5.0f;
  f.yaxisdata[0] = -1.0f;
  f.yaxisdata[1] = 2.0f;
  const FigureAxes axes(f);
  EXPECT_DOUBLE_EQ(axes.X(0.0), 10.0);
  EXPECT_DOUBLE_EQ(axes.X(5.0), 110.0);
  EXPECT_DOUBLE_EQ(axes.X(2.5), 60.0);
  EXPECT_DOUBLE_EQ(axes.X(6.0), 130.0);  // beyond the axis: extrapolated (callers clamp)
  EXPECT_DOUBLE_EQ(axes.Y(-1.0), 200.0);
  EXPECT_DOUBLE_EQ(axes.Y(2.0), 50.0);
  EXPECT_DOUBLE_EQ(axes.Y(0.5), 125.0);
  // an empty data range maps everything to the axis' first pixel
  f.xaxisdata[1] = 0.0f;
  EXPECT_DOUBLE_EQ(FigureAxes(f).X(3.0), 10.0);
}

}  // namespace
}  // namespace ddp::twin::render
