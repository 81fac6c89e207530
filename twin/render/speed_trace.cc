#include "twin/render/speed_trace.h"

#include <algorithm>
#include <cstdio>

#include "twin/render/inset_figure.h"

namespace ddp::twin::render {

SpeedTracePainter::SpeedTracePainter() : figure_(MakeInsetFigure()) {
  figure_->gridsize[1] = 4;
  std::snprintf(figure_->xformat, sizeof figure_->xformat, "%%.0f");
  std::snprintf(figure_->yformat, sizeof figure_->yformat, "%%.1f");
}

SpeedTracePainter::~SpeedTracePainter() = default;

void SpeedTracePainter::Draw(const SpeedTrace& trace, double now, mjrRect inset,
                             int frame_height, const mjrContext* context,
                             std::vector<TextLabel>* labels) {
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
  const InsetFrame frame(inset, frame_height, false);
  mjvFigure* f = figure_.get();
  ClearLines(f);
  f->range[0][0] = static_cast<float>(t0);
  f->range[0][1] = static_cast<float>(std::max(t0 + trace.window_s, now));
  f->range[1][0] = 0.0f;
  f->range[1][1] = static_cast<float>(trace.v_max);
  AddLine(t_, v_, {0.35f, 0.75f, 1.0f, 1.0f}, f);
  mjr_figure(frame.plot(), f, context);
  frame.Labels(*f, "speed", "v (m/s)", "t (s)", labels);
}

}  // namespace ddp::twin::render
