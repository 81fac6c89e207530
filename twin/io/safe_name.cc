#include "twin/io/safe_name.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ddp::twin {

bool IsSafeName(std::string_view name) {
  if (name.empty() || name.size() > kMaxNameLength) return false;
  if (name.front() == '.' || name.front() == '-') return false;
  // ASCII ranges by hand: std::isalnum would follow the locale
  return std::all_of(name.begin(), name.end(), [](char c) {
    const bool letter = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z');
    return letter || (c >= '0' && c <= '9') || c == '_' || c == '.' || c == '-';
  });
}

std::filesystem::path PathInside(const std::filesystem::path& dir, std::string_view file_name) {
  const bool one_component =
      !file_name.empty() && file_name != "." && file_name != ".." &&
      file_name.find_first_of(std::string_view("/\0", 2)) == std::string_view::npos;
  if (!one_component) {
    throw std::invalid_argument("'" + std::string(file_name) + "' is not a file name inside " +
                                dir.string());
  }
  return dir / file_name;
}

}  // namespace ddp::twin
