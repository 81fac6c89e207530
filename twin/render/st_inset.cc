#include "twin/render/st_inset.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "twin/render/inset_figure.h"

namespace ddp::twin::render {
namespace {

constexpr Rgba kDecisionColour{1.0f, 1.0f, 1.0f, 1.0f};
constexpr Rgba kRevealColour{1.0f, 0.2f, 0.9f, 1.0f};
constexpr float kBandAlpha = 0.45f;

bool IsEmpty(const StInset& st) {
  return st.futures.empty() && st.trunk.t.size() < 2 && st.branches.empty();
}

void Extend(const std::vector<double>& v, double* lo, double* hi) {
  for (const double x : v) {
    if (!std::isfinite(x)) continue;
    *lo = std::min(*lo, x);
    *hi = std::max(*hi, x);
  }
}

std::array<double, 2> SRange(const StInset& st) {
  if (st.s_range) return *st.s_range;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  Extend(st.trunk.s, &lo, &hi);
  for (const StCurve& c : st.branches) Extend(c.s, &lo, &hi);
  for (const StFuture& f : st.futures) {
    for (const StBand& b : f.obstacles) {
      Extend(b.s_lo, &lo, &hi);
      Extend(b.s_hi, &lo, &hi);
    }
  }
  if (!(hi > lo)) return {std::isfinite(lo) ? lo - 1.0 : 0.0, std::isfinite(lo) ? lo + 1.0 : 1.0};
  // padded, but not below 0 when the data is not (a "-0" tick reads as a bug)
  const double pad = 0.05 * (hi - lo);
  return {lo >= 0.0 ? std::max(0.0, lo - pad) : lo - pad, hi + pad};
}

std::string Fixed1(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

}  // namespace

StInsetPainter::StInsetPainter() : figure_(MakeInsetFigure()) {}
StInsetPainter::~StInsetPainter() = default;

void StInsetPainter::Draw(const StInset& st, mjrRect inset, int frame_height, Fonts* fonts,
                          const mjrContext* context, std::vector<TextLabel>* labels) {
  if (IsEmpty(st)) return;
  const InsetFrame frame(inset, frame_height, true);
  const mjrRect viewport = frame.plot();
  mjvFigure* f = figure_.get();
  const std::array<double, 2> s = SRange(st);
  f->range[0][0] = 0.0f;
  f->range[0][1] = static_cast<float>(st.horizon_s);
  f->range[1][0] = static_cast<float>(s[0]);
  f->range[1][1] = static_cast<float>(s[1]);
  std::snprintf(f->xformat, sizeof f->xformat, "%%.0f");
  std::snprintf(f->yformat, sizeof f->yformat, "%%.0f");
  std::string title = "ST";
  if (st.decision_time_s) title += "  t_d " + Fixed1(*st.decision_time_s) + " s";
  if (st.reveal_time_s) title += "  reveal " + Fixed1(*st.reveal_time_s) + " s";

  // pass 1: background, grid and ticks; it also fixes the axes' pixels for the bands
  ClearLines(f);
  const float figure_alpha = f->figurergba[3], pane_alpha = f->panergba[3];
  mjr_figure(viewport, f, context);

  const FigureAxes axes(*f);
  const double x_lo = std::min(axes.x_pixel[0], axes.x_pixel[1]);
  const double x_hi = std::max(axes.x_pixel[0], axes.x_pixel[1]);
  const double y_lo = std::min(axes.y_pixel[0], axes.y_pixel[1]);
  const double y_hi = std::max(axes.y_pixel[0], axes.y_pixel[1]);
  for (const StFuture& future : st.futures) {
    for (const StBand& band : future.obstacles) {
      const size_t n = std::min({band.t.size(), band.s_lo.size(), band.s_hi.size()});
      for (size_t k = 0; k < n; ++k) {
        // sample k holds until sample k + 1 (the last for one more sample spacing)
        const double dt =
            k + 1 < n ? band.t[k + 1] - band.t[k] : (n > 1 ? band.t[k] - band.t[k - 1] : 0.1);
        const double x0 = std::clamp(axes.X(band.t[k]), x_lo, x_hi);
        const double x1 = std::clamp(axes.X(band.t[k] + dt), x_lo, x_hi);
        const double y0 = std::clamp(axes.Y(band.s_lo[k]), y_lo, y_hi);
        const double y1 = std::clamp(axes.Y(band.s_hi[k]), y_lo, y_hi);
        const int l = static_cast<int>(std::lround(x0));
        const int b = static_cast<int>(std::lround(y0));
        const int w = static_cast<int>(std::lround(x1)) - l;
        const int h = std::max(1, static_cast<int>(std::lround(y1)) - b);
        if (w <= 0) continue;
        mjr_rectangle({l, b, w, h}, future.colour.r, future.colour.g, future.colour.b, kBandAlpha);
      }
    }
  }

  // pass 2: the lines over the bands, on a transparent figure with the same axes
  for (const StCurve& branch : st.branches) AddLine(branch.t, branch.s, branch.colour, f);
  AddLine(st.trunk.t, st.trunk.s, st.trunk.colour, f);
  if (st.decision_time_s) {
    AddLine({*st.decision_time_s, *st.decision_time_s}, {s[0], s[1]}, kDecisionColour, f);
  }
  if (st.reveal_time_s) {
    AddLine({*st.reveal_time_s, *st.reveal_time_s}, {s[0], s[1]}, kRevealColour, f);
  }
  f->figurergba[3] = 0.0f;
  f->panergba[3] = 0.0f;
  mjr_figure(viewport, f, context);
  f->figurergba[3] = figure_alpha;
  f->panergba[3] = pane_alpha;
  frame.Labels(*f, title, "s (m)", "t (s)", labels);
  frame.Legend(st.futures, fonts, labels);
}

}  // namespace ddp::twin::render
