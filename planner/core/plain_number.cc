#include "planner/core/plain_number.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace ddp::planner {

bool IsPlainDecimal(std::string_view s, bool whole_only) {
  size_t i = 0;
  const size_t n = s.size();
  auto digits = [&] {
    const size_t start = i;
    while (i < n && s[i] >= '0' && s[i] <= '9') ++i;
    return i - start;
  };
  if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
  const size_t whole_start = i;
  const size_t whole = digits();
  if (whole > 1 && s[whole_start] == '0') return false;
  if (whole_only) return whole > 0 && i == n;
  size_t fraction = 0;
  if (i < n && s[i] == '.') {
    ++i;
    fraction = digits();
  }
  if (whole == 0 && fraction == 0) return false;
  if (i < n && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  return i == n;
}

std::optional<double> ParsePlainNumber(std::string_view text) {
  if (!IsPlainDecimal(text, false)) return std::nullopt;
  const std::string s(text);  // strtod needs the terminating NUL
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(s.c_str(), &end);
  // ERANGE: overflow (1e999) and also underflow (1e-400); a denormal or zero is not what the
  // text says, so both are refused
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(x)) return std::nullopt;
  return x;
}

std::optional<std::int64_t> ParsePlainInteger(std::string_view text) {
  if (!IsPlainDecimal(text, true)) return std::nullopt;
  const std::string s(text);
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE) return std::nullopt;
  return static_cast<std::int64_t>(v);
}

}  // namespace ddp::planner
