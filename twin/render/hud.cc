#include "twin/render/hud.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

#include "twin/render/text_layer.h"

namespace ddp::twin::render {
namespace {

constexpr Rgba kBackground{0.04f, 0.04f, 0.07f, 0.55f};  // translucent: the scene shows through
constexpr Rgba kLabel{0.7f, 0.72f, 0.78f, 1.0f};
constexpr Rgba kValue{1.0f, 1.0f, 1.0f, 1.0f};
constexpr Rgba kEmergencyRed{0.9f, 0.0f, 0.0f, 1.0f};

std::string Printf(const char* format, double v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// badge fill and text colours per status level
void BadgeColours(StatusLevel level, Rgba* fill, Rgba* text) {
  switch (level) {
    case StatusLevel::kOk:
      *fill = {0.1f, 0.45f, 0.15f, 0.9f};
      *text = {1.0f, 1.0f, 1.0f, 1.0f};
      return;
    case StatusLevel::kFallback:
      *fill = {1.0f, 0.6f, 0.0f, 0.95f};
      *text = {0.0f, 0.0f, 0.0f, 1.0f};
      return;
    case StatusLevel::kEmergency:
      *fill = {0.9f, 0.0f, 0.0f, 0.95f};
      *text = {1.0f, 1.0f, 1.0f, 1.0f};
      return;
  }
}

// One row of the block: label/value pairs, laid out left to right.
struct Row {
  std::vector<TextLabel> parts;
  int width = 0;
  void Add(const std::string& text, bool mono, const Rgba& colour, int px, Fonts* fonts,
           int gap_after) {
    TextLabel l;
    l.text = text;
    l.x = width;
    l.px = px;
    l.colour = colour;
    l.mono = mono;
    width += (mono ? fonts->mono : fonts->sans).Width(text, px) + gap_after;
    parts.push_back(std::move(l));
  }
};

}  // namespace

void DrawHud(const HudFields& hud, const std::vector<StFuture>& futures, double t, Fonts* fonts,
             Image* image) {
  const int px = TextPixels(image->height);
  const int pad = std::max(3, px / 2), gap = px / 2, line = fonts->sans.LineHeight(px);
  const int margin = std::max(4, image->height / 80);
  const int small = std::max(9, px * 4 / 5);

  std::vector<Row> rows(1);
  rows[0].Add(hud.planner.empty() ? "plan" : hud.planner, false, kValue, px, fonts, gap);
  const int badge_x = rows[0].width;
  const std::string status = Upper(hud.status.empty() ? "ok" : hud.status);
  const int badge_w = fonts->sans.Width(status, small) + 2 * pad;
  rows[0].width += badge_w;

  Row timing;
  timing.Add("t", false, kLabel, px, fonts, gap / 2);
  timing.Add(Printf("%.2f s", t), true, kValue, px, fonts, gap * 2);
  timing.Add("v", false, kLabel, px, fonts, gap / 2);
  timing.Add(Printf("%.2f m/s", hud.speed_mps), true, kValue, px, fonts, 0);
  rows.push_back(std::move(timing));
  Row decision;
  decision.Add("t_d", false, kLabel, px, fonts, gap / 2);
  decision.Add(hud.decision_time_s ? Printf("%.2f s", *hud.decision_time_s) : "-", true, kValue, px,
               fonts, gap * 2);
  if (hud.reveal_time_s) {
    decision.Add("reveal", false, kLabel, px, fonts, gap / 2);
    decision.Add(Printf("%.2f s", *hud.reveal_time_s), true, kValue, px, fonts, 0);
  }
  rows.push_back(std::move(decision));
  for (const std::string& note : hud.notes) {
    Row r;
    r.Add(note, false, kLabel, small, fonts, 0);
    rows.push_back(std::move(r));
  }
  // the legend, the likeliest futures first: a swatch in the future's colour, its name (cut
  // to a third of the frame's width: joint futures of five agents are long), its posterior
  std::vector<int> order(futures.size());
  for (size_t j = 0; j < order.size(); ++j) order[j] = static_cast<int>(j);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return futures[a].probability > futures[b].probability; });
  const int swatch = std::max(6, small * 3 / 4);
  const int shown = std::min(static_cast<int>(futures.size()), kHudLegendRows);
  const int legend_top = static_cast<int>(rows.size());
  for (int k = 0; k < shown; ++k) {
    const int j = order[k];
    Row r;
    r.width = swatch + gap / 2;
    const bool followed = hud.followed_future && *hud.followed_future == j;
    r.Add(fonts->sans.Fit(futures[j].name, small, image->width / 3), false,
          followed ? kValue : kLabel, small, fonts, gap / 2);
    r.Add(Printf("%.0f%%", 100.0 * futures[j].probability), true, kValue, small, fonts, 0);
    rows.push_back(std::move(r));
  }
  if (static_cast<int>(futures.size()) > shown) {
    Row r;
    r.Add("+" + std::to_string(futures.size() - shown) + " more", false, kLabel, small, fonts, 0);
    rows.push_back(std::move(r));
  }

  int width = 0;
  for (const Row& r : rows) width = std::max(width, r.width);
  const int x0 = margin, y0 = margin;
  FillRect(x0, y0, width + 2 * pad, static_cast<int>(rows.size()) * line + 2 * pad, kBackground,
           image);
  Rgba fill, ink;
  BadgeColours(hud.status_level, &fill, &ink);
  const int bx = x0 + pad + badge_x;
  FillRect(bx, y0 + pad, badge_w, line, fill, image);
  fonts->sans.Draw(status, bx + pad, y0 + pad + (line - fonts->sans.LineHeight(small)) / 2, small,
                   ink, image);
  for (size_t i = 0; i < rows.size(); ++i) {
    const int y = y0 + pad + static_cast<int>(i) * line;
    const int k = static_cast<int>(i) - legend_top;
    if (k >= 0 && k < shown) {
      const Rgba c = futures[order[k]].colour;
      FillRect(x0 + pad, y + (line - swatch) / 2, swatch, swatch, {c.r, c.g, c.b, 1.0f}, image);
    }
    std::vector<TextLabel> parts = rows[i].parts;
    for (TextLabel& l : parts) {
      l.x += x0 + pad;
      l.y = y + (line - (l.mono ? fonts->mono : fonts->sans).LineHeight(l.px)) / 2;
    }
    DrawLabels(parts, fonts, image);
  }

  if (hud.status_level == StatusLevel::kEmergency) {
    // a red frame round the picture: visible even in a small thumbnail
    const int w = image->width, h = image->height, k = std::max(3, h / 60);
    FillRect(0, 0, w, k, kEmergencyRed, image);
    FillRect(0, h - k, w, k, kEmergencyRed, image);
    FillRect(0, 0, k, h, kEmergencyRed, image);
    FillRect(w - k, 0, k, h, kEmergencyRed, image);
  }
}

}  // namespace ddp::twin::render
