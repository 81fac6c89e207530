#include "twin/io/number_format.h"

#include <cstdio>

namespace ddp::twin {

namespace {

// printf's `spec` ("%.*f" or "%.*g") at `digits`, sized to fit (%f of 1e300 needs 300 chars)
std::string Printf(const char* spec, int digits, double v) {
  const int n = std::snprintf(nullptr, 0, spec, digits, v);
  if (n <= 0) return {};
  std::string text(static_cast<size_t>(n) + 1, '\0');
  std::snprintf(text.data(), text.size(), spec, digits, v);
  text.resize(static_cast<size_t>(n));
  return text;
}

}  // namespace

std::string FormatFixed(double v, int decimals) {
  std::string text = Printf("%.*f", decimals, v);
  // only a sign, zeros and the point: the value rounded to zero
  if (!text.empty() && text[0] == '-' && text.find_first_not_of("-0.") == std::string::npos) {
    text.erase(0, 1);
  }
  return text;
}

std::string FormatGeneral(double v, int significant) { return Printf("%.*g", significant, v); }

}  // namespace ddp::twin
