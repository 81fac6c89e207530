#include "twin/render/inset_figure.h"

#include <algorithm>

namespace ddp::twin::render {

std::unique_ptr<mjvFigure> MakeInsetFigure() {
  auto f = std::make_unique<mjvFigure>();
  mjv_defaultFigure(f.get());
  f->flg_legend = 0;
  f->flg_extend = 0;
  f->flg_ticklabel[0] = 1;
  f->flg_ticklabel[1] = 1;
  f->linewidth = 2.0f;
  f->gridwidth = 1.0f;
  f->gridsize[0] = 6;
  f->gridsize[1] = 5;
  const float grid[3] = {0.45f, 0.45f, 0.5f};
  std::copy(grid, grid + 3, f->gridrgb);
  const float figure[4] = {0.05f, 0.05f, 0.08f, 0.7f};
  std::copy(figure, figure + 4, f->figurergba);
  const float pane[4] = {0.1f, 0.1f, 0.14f, 0.6f};
  std::copy(pane, pane + 4, f->panergba);
  const float legend[4] = {0.05f, 0.05f, 0.08f, 0.6f};
  std::copy(legend, legend + 4, f->legendrgba);
  const float text[3] = {0.95f, 0.95f, 0.95f};
  std::copy(text, text + 3, f->textrgb);
  ClearLines(f.get());
  return f;
}

void ClearLines(mjvFigure* figure) {
  std::fill(figure->linepnt, figure->linepnt + mjMAXLINE, 0);
  for (auto& name : figure->linename) name[0] = '\0';
}

int AddLine(const std::vector<double>& x, const std::vector<double>& y, const Rgba& colour,
            mjvFigure* figure) {
  const int n = static_cast<int>(std::min(x.size(), y.size()));
  if (n < 2) return -1;
  int line = 0;
  while (line < mjMAXLINE && figure->linepnt[line] > 0) ++line;
  if (line == mjMAXLINE) return -1;
  const int m = std::min(n, mjMAXLINEPNT);
  for (int j = 0; j < m; ++j) {
    // evenly spaced samples, first and last kept
    const int i = m == n ? j : static_cast<int>(static_cast<long long>(j) * (n - 1) / (m - 1));
    figure->linedata[line][2 * j] = static_cast<float>(x[i]);
    figure->linedata[line][2 * j + 1] = static_cast<float>(y[i]);
  }
  figure->linepnt[line] = m;
  figure->linergb[line][0] = colour.r;
  figure->linergb[line][1] = colour.g;
  figure->linergb[line][2] = colour.b;
  return line;
}

FigureAxes::FigureAxes(const mjvFigure& f)
    : x_pixel{f.xaxispixel[0], f.xaxispixel[1]},
      y_pixel{f.yaxispixel[0], f.yaxispixel[1]},
      x_data{f.xaxisdata[0], f.xaxisdata[1]},
      y_data{f.yaxisdata[0], f.yaxisdata[1]} {}

double FigureAxes::X(double x) const {
  const double span = x_data[1] - x_data[0];
  return x_pixel[0] + (span > 0 ? (x - x_data[0]) / span : 0.0) * (x_pixel[1] - x_pixel[0]);
}

double FigureAxes::Y(double y) const {
  const double span = y_data[1] - y_data[0];
  return y_pixel[0] + (span > 0 ? (y - y_data[0]) / span : 0.0) * (y_pixel[1] - y_pixel[0]);
}

}  // namespace ddp::twin::render
