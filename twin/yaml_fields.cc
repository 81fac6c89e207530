#include "twin/yaml_fields.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

namespace ddp::twin {

int EditDistance(std::string_view a, std::string_view b) {
  const size_t n = a.size(), m = b.size();
  std::vector<std::vector<int>> d(n + 1, std::vector<int>(m + 1, 0));
  for (size_t i = 0; i <= n; ++i) d[i][0] = static_cast<int>(i);
  for (size_t j = 0; j <= m; ++j) d[0][j] = static_cast<int>(j);
  for (size_t i = 1; i <= n; ++i) {
    for (size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

Field Field::Parse(const std::string& text, const std::string& file) {
  auto label = std::make_shared<const std::string>(file);
  try {
    return Field(YAML::Load(text), "", label);
  } catch (const YAML::ParserException& e) {
    throw InputError(file + ": line " + std::to_string(e.mark.line + 1) + ", column " +
                     std::to_string(e.mark.column + 1) + ": YAML does not parse: " + e.msg);
  }
}

Field Field::Load(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot read the file");
  std::stringstream text;
  text << in.rdbuf();
  return Parse(text.str(), file.string());
}

void Field::Fail(const std::string& problem) const {
  throw InputError(*file_ + ": " + (path_.empty() ? "" : path_ + ": ") + problem);
}

void Field::RequireMap() const {
  if (!node_.IsMap()) Fail("expected a mapping of keys to values");
}

Field Field::Get(const std::string& key) const {
  std::optional<Field> f = Find(key);
  if (!f) Field(YAML::Node(), path_.empty() ? key : path_ + "." + key, file_).Fail("missing");
  return *f;
}

std::optional<Field> Field::Find(const std::string& key) const {
  RequireMap();
  const YAML::Node child = node_[key];
  if (!child.IsDefined() || child.IsNull()) return std::nullopt;
  return Field(child, path_.empty() ? key : path_ + "." + key, file_);
}

Field Field::At(size_t i) const {
  if (!node_.IsSequence()) Fail("expected a list");
  return Field(node_[i], path_ + "[" + std::to_string(i) + "]", file_);
}

size_t Field::Size() const {
  if (!node_.IsSequence()) Fail("expected a list");
  return node_.size();
}

double Field::Number() const {
  if (!node_.IsScalar()) Fail("expected a number");
  const std::string& s = node_.Scalar();
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) {
    Fail("expected a finite number, got '" + s + "'");
  }
  return v;
}

std::int64_t Field::Integer() const {
  if (!node_.IsScalar()) Fail("expected a whole number");
  const std::string& s = node_.Scalar();
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) {
    Fail("expected a whole number, got '" + s + "'");
  }
  return v;
}

bool Field::Bool() const {
  if (node_.IsScalar()) {
    const std::string& s = node_.Scalar();
    if (s == "true") return true;
    if (s == "false") return false;
    Fail("expected true or false, got '" + s + "'");
  }
  Fail("expected true or false");
}

std::string Field::String() const {
  if (!node_.IsScalar()) Fail("expected a text value");
  return node_.Scalar();
}

void Field::CheckKeys(std::initializer_list<std::string_view> known) const {
  RequireMap();
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) Fail("keys must be plain text");
    const std::string key = kv.first.Scalar();
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string_view best;
    int best_distance = 3;
    for (const std::string_view k : known) {
      const int dist = EditDistance(key, k);
      if (dist < best_distance) best_distance = dist, best = k;
    }
    // far from every known key: someone else's annotation, which the format allows
    if (best.empty()) continue;
    Field(kv.second, path_.empty() ? key : path_ + "." + key, file_)
        .Fail("unknown key '" + key + "' (did you mean '" + std::string(best) + "'?)");
  }
}

}  // namespace ddp::twin
