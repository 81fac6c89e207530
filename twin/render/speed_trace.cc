#include "twin/render/speed_trace.h"

#include <algorithm>
#include <cstdio>

#include "twin/render/inset_figure.h"

namespace ddp::twin::render {

SpeedTracePainter::SpeedTracePainter() : figure_(MakeInsetFigure()) {
  figure_->gridsize[1] = 4;
  std::snprintf(figure_->title, sizeof figure_->title, "speed (m/s)");
  std::snprintf(figure_->xformat, sizeof figure_->xformat, "%%.0f");
  std::snprintf(figure_->yformat, sizeof figure_->yformat, "%%.1f");
}

SpeedTracePainter::~SpeedTracePainter() = default;

void SpeedTracePainter::Draw(const SpeedTrace& trace, double now, mjrRect viewport,
                             const mjrContext* context) {
  const size_t n = std::min(trace.t.size(), trace.v.size());
  const double t0 = std::max(0.0, now - trace.window_s);
  t_.clear();
  v_.clear();
  for (size_t i = 0; i < n; ++i) {
    if (trace.t[i] < t0 || trace.t[i] > now) continue;
    t_.push_back(trace.t[i]);
    v_.push_back(trace.v[i]);
  }
  if (t_.size() < 2) return;
  mjvFigure* f = figure_.get();
  ClearLines(f);
  f->range[0][0] = static_cast<float>(t0);
  f->range[0][1] = static_cast<float>(std::max(t0 + trace.window_s, now));
  f->range[1][0] = 0.0f;
  f->range[1][1] = static_cast<float>(trace.v_max);
  AddLine(t_, v_, {0.35f, 0.75f, 1.0f, 1.0f}, f);
  mjr_figure(viewport, f, context);
}

}  // namespace ddp::twin::render
