#include "twin/render/inset_figure.h"

#include <algorithm>
#include <cstdio>

namespace ddp::twin::render {

std::unique_ptr<mjvFigure> MakeInsetFigure() {
  auto f = std::make_unique<mjvFigure>();
  mjv_defaultFigure(f.get());
  f->flg_legend = 0;
  f->flg_extend = 0;
  f->flg_ticklabel[0] = 0;
  f->flg_ticklabel[1] = 0;
  f->linewidth = 2.0f;
  f->gridwidth = 1.0f;
  f->gridsize[0] = 6;
  f->gridsize[1] = 5;
  const float grid[3] = {0.45f, 0.45f, 0.5f};
  std::copy(grid, grid + 3, f->gridrgb);
  const float figure[4] = {0.0f, 0.0f, 0.0f, 0.0f};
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

namespace {

constexpr Rgba kInsetText{0.95f, 0.95f, 0.95f, 1.0f};
constexpr Rgba kInsetBackground{0.05f, 0.05f, 0.08f, 0.7f};

std::string Tick(const char* format, float v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, format, static_cast<double>(v));
  return buf;
}

}  // namespace

InsetFrame::InsetFrame(mjrRect viewport, int frame_height, bool legend)
    : viewport_(viewport),
      frame_height_(frame_height),
      px_(std::max(9, TextPixels(frame_height) * 4 / 5)),
      line_(px_ * 5 / 4) {
  mjr_rectangle(viewport, kInsetBackground.r, kInsetBackground.g, kInsetBackground.b,
                kInsetBackground.a);
  const int left = 3 * px_, bottom = line_ + px_ / 2, top = (legend ? 2 : 1) * line_ + px_ / 4;
  plot_ = {viewport.left + left, viewport.bottom + bottom,
           std::max(1, viewport.width - left - px_ / 2),
           std::max(1, viewport.height - bottom - top)};
}

void InsetFrame::Labels(const mjvFigure& f, const std::string& title, const std::string& ylabel,
                        const std::string& xlabel, std::vector<TextLabel>* out) const {
  // GL rows count from the bottom, the image's from the top
  const int top = frame_height_ - (viewport_.bottom + viewport_.height);
  const int x = viewport_.left + px_ / 3;
  out->push_back({title + "   " + ylabel, x, top + px_ / 8, px_, kInsetText, Align::kLeft, false});
  const int right = viewport_.left + viewport_.width - px_ / 3;
  const int bottom = frame_height_ - viewport_.bottom - line_;
  out->push_back({xlabel, right, bottom, px_, kInsetText, Align::kRight, false});
  const FigureAxes axes(f);
  const int tick_px = std::max(8, px_ * 9 / 10);
  const int nx = std::max(2, f.gridsize[0]), ny = std::max(2, f.gridsize[1]);
  for (int k = 0; k < nx; ++k) {
    const float v = axes.x_data[0] + (axes.x_data[1] - axes.x_data[0]) * k / (nx - 1);
    const int px = static_cast<int>(axes.X(v));
    // the last tick would meet the x axis' label: skipped
    if (k == nx - 1) break;
    out->push_back({Tick(f.xformat, v), px, frame_height_ - axes.y_pixel[0] + px_ / 8, tick_px,
                    kInsetText, k == 0 ? Align::kLeft : Align::kCentre, true});
  }
  for (int k = 0; k < ny; ++k) {
    const float v = axes.y_data[0] + (axes.y_data[1] - axes.y_data[0]) * k / (ny - 1);
    const int py = frame_height_ - static_cast<int>(axes.Y(v)) - tick_px / 2;
    out->push_back({Tick(f.yformat, v), axes.x_pixel[0] - px_ / 4, py, tick_px, kInsetText,
                    Align::kRight, true});
  }
}

void InsetFrame::Legend(const std::vector<StFuture>& futures, Fonts* fonts,
                        std::vector<TextLabel>* out) const {
  const int y = frame_height_ - (viewport_.bottom + viewport_.height) + line_;
  int x = viewport_.left + px_ / 3;
  const int right = viewport_.left + viewport_.width - px_ / 3;
  for (const StFuture& f : futures) {
    // a long name is cut to what is left of the row; nothing fits after "…"
    const std::string name = fonts->sans.Fit(f.name, px_, right - x);
    out->push_back(
        {name, x, y, px_, {f.colour.r, f.colour.g, f.colour.b, 1.0f}, Align::kLeft, false});
    x += fonts->sans.Width(name, px_) + px_;
    if (x >= right || name != f.name) break;
  }
}

}  // namespace ddp::twin::render
