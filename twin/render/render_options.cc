#include "twin/render/render_options.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace ddp::twin::render {
namespace {

bool ParseInt(std::string_view s, int* out) {
  if (s.empty()) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), *out);
  return ec == std::errc() && end == s.data() + s.size();
}

}  // namespace

const char* ToString(Quality quality) { return quality == Quality::kFast ? "fast" : "pretty"; }

Quality ParseQuality(std::string_view name) {
  if (name == "fast") return Quality::kFast;
  if (name == "pretty") return Quality::kPretty;
  throw std::invalid_argument("--quality: '" + std::string(name) + "' (expected fast or pretty)");
}

OverlaySet ParseOverlays(std::string_view spec) {
  if (spec == "all") return {};
  OverlaySet set{false, false, false, false};
  if (spec == "none") return set;
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("--overlay: '" + std::string(spec) + "': " + why +
                                 " (expected all, none or a list of hud, st, paths, speed)");
  };
  size_t start = 0;
  while (start <= spec.size()) {
    const size_t comma = std::min(spec.find(',', start), spec.size());
    const std::string_view item = spec.substr(start, comma - start);
    if (item == "hud") {
      set.hud = true;
    } else if (item == "st") {
      set.st = true;
    } else if (item == "paths") {
      set.paths = true;
    } else if (item == "speed") {
      set.speed = true;
    } else {
      throw bad(item.empty() ? "empty item" : "unknown overlay '" + std::string(item) + "'");
    }
    start = comma + 1;
  }
  return set;
}

std::string ToString(const OverlaySet& o) {
  if (o.hud && o.st && o.paths && o.speed) return "all";
  std::string s;
  for (const auto& [on, name] : {std::pair{o.hud, "hud"}, std::pair{o.st, "st"},
                                 std::pair{o.paths, "paths"}, std::pair{o.speed, "speed"}}) {
    if (!on) continue;
    if (!s.empty()) s += ',';
    s += name;
  }
  return s.empty() ? "none" : s;
}

FrameSize ParseFrameSize(std::string_view spec) {
  const size_t x = spec.find('x');
  FrameSize size;
  if (x == std::string_view::npos || !ParseInt(spec.substr(0, x), &size.width) ||
      !ParseInt(spec.substr(x + 1), &size.height)) {
    throw std::invalid_argument("--size: '" + std::string(spec) + "' (expected WxH, e.g. 640x480)");
  }
  if (size.width < 16 || size.height < 16 || size.width > 4096 || size.height > 4096) {
    throw std::invalid_argument("--size: '" + std::string(spec) +
                                "': width and height must be in [16, 4096]");
  }
  if (size.width % 2 != 0 || size.height % 2 != 0) {
    throw std::invalid_argument("--size: '" + std::string(spec) +
                                "': width and height must be even (H.264 4:2:0)");
  }
  return size;
}

}  // namespace ddp::twin::render
