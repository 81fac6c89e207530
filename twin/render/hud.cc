#include "twin/render/hud.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <string>

namespace ddp::twin::render {
namespace {

std::string Seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

void AddField(const char* label, const std::string& value, std::string* labels,
              std::string* values) {
  if (!labels->empty()) {
    *labels += '\n';
    *values += '\n';
  }
  *labels += label;
  *values += value;
}

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

void DrawHud(const HudFields& hud, double t, mjrRect viewport, const mjrContext* context) {
  std::string labels, values;
  if (!hud.scenario.empty()) AddField("scenario", hud.scenario, &labels, &values);
  if (!hud.planner.empty()) AddField("planner", hud.planner, &labels, &values);
  if (!hud.truth.empty()) AddField("truth", hud.truth, &labels, &values);
  AddField("time", Seconds(t), &labels, &values);
  char speed[32];
  std::snprintf(speed, sizeof speed, "%.2f m/s", hud.speed_mps);
  AddField("speed", speed, &labels, &values);
  AddField("t_d", hud.decision_time_s ? Seconds(*hud.decision_time_s) : "-", &labels, &values);
  if (hud.reveal_time_s) AddField("reveal", Seconds(*hud.reveal_time_s), &labels, &values);
  for (const std::string& note : hud.notes) {
    const size_t colon = note.find(':');
    AddField(colon == std::string::npos ? "" : note.substr(0, colon).c_str(),
             colon == std::string::npos ? note : note.substr(colon + 1), &labels, &values);
  }
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, viewport, labels.c_str(), values.c_str(), context);

  // status badge, top right; its size follows the font, which follows the frame height
  const int h = std::max(18, viewport.height / 14);
  const int w = std::max(90, viewport.width / 5);
  const int margin = std::max(4, viewport.height / 80);
  const mjrRect badge = {viewport.left + viewport.width - w - margin,
                         viewport.bottom + viewport.height - h - margin, w, h};
  const std::string text = Upper(hud.status.empty() ? "ok" : hud.status);
  switch (hud.status_level) {
    case StatusLevel::kOk:
      mjr_label(badge, mjFONT_NORMAL, text.c_str(), 0.1f, 0.45f, 0.15f, 0.75f, 1.0f, 1.0f, 1.0f,
                context);
      break;
    case StatusLevel::kFallback:
      mjr_label(badge, mjFONT_NORMAL, text.c_str(), 1.0f, 0.6f, 0.0f, 0.95f, 0.0f, 0.0f, 0.0f,
                context);
      break;
    case StatusLevel::kEmergency: {
      mjr_label(badge, mjFONT_NORMAL, text.c_str(), 0.9f, 0.0f, 0.0f, 0.95f, 1.0f, 1.0f, 1.0f,
                context);
      // a red frame round the picture: visible even in a small thumbnail
      const int t = std::max(3, viewport.height / 60);
      const int l = viewport.left, b = viewport.bottom, vw = viewport.width, vh = viewport.height;
      mjr_rectangle({l, b, vw, t}, 0.9f, 0.0f, 0.0f, 1.0f);
      mjr_rectangle({l, b + vh - t, vw, t}, 0.9f, 0.0f, 0.0f, 1.0f);
      mjr_rectangle({l, b, t, vh}, 0.9f, 0.0f, 0.0f, 1.0f);
      mjr_rectangle({l + vw - t, b, t, vh}, 0.9f, 0.0f, 0.0f, 1.0f);
      break;
    }
  }
}

}  // namespace ddp::twin::render
