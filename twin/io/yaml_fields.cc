#include "twin/io/yaml_fields.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <utility>
#include <vector>

#include "planner/core/plain_number.h"
#include "planner/io/input_file.h"
#include "twin/io/yaml_document.h"

namespace ddp::twin {
namespace {

// Why a scalar that is not plain decimal was refused, for the message.
std::string NotDecimalHint(const std::string& s) {
  const size_t at = (!s.empty() && (s[0] == '+' || s[0] == '-')) ? 1 : 0;
  if (s.size() > at + 1 && s[at] == '0' && std::isalnum(static_cast<unsigned char>(s[at + 1]))) {
    return " (write it in decimal: hexadecimal, octal, binary and leading zeros are not accepted)";
  }
  return "";
}

// Walks the parsed tree once: keys given twice, nesting depth and node count. yaml-cpp 0.7
// keeps every pair of a mapping in order and answers node[key] with the first, so a repeated
// key would otherwise be dropped silently.
class TreeCheck {
 public:
  explicit TreeCheck(const std::string& file) : file_(file) {}

  void Walk(const YAML::Node& node, const std::string& path, int depth) {
    if (++nodes_ > kMaxYamlNodes) {
      Fail(path,
           "more than " + std::to_string(kMaxYamlNodes) + " values (aliases expand too far?)");
    }
    if (depth > kMaxYamlDepth) {
      Fail(path, "nested deeper than " + std::to_string(kMaxYamlDepth) + " levels");
    }
    if (node.IsSequence()) {
      for (size_t i = 0; i < node.size(); ++i) {
        Walk(node[i], path + "[" + std::to_string(i) + "]", depth + 1);
      }
    } else if (node.IsMap()) {
      std::map<std::string, int> seen;  // key → line (1-based) of its first occurrence
      for (const auto& kv : node) {
        // non-scalar keys are refused where the key is read (Field::CheckKeys)
        const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string();
        const std::string child = path.empty() ? key : path + "." + key;
        if (kv.first.IsScalar()) {
          const int line = kv.first.Mark().line + 1;
          const auto [it, fresh] = seen.emplace(key, line);
          if (!fresh) {
            Fail(child, "key '" + key + "' given twice (lines " + std::to_string(it->second) +
                            " and " + std::to_string(line) + ")");
          }
        }
        Walk(kv.second, child, depth + 1);
      }
    }
  }

 private:
  [[noreturn]] void Fail(const std::string& path, const std::string& problem) const {
    throw InputError(EscapeControl(file_ + ": " + (path.empty() ? "" : path + ": ") + problem));
  }

  const std::string& file_;
  long nodes_ = 0;
};

}  // namespace

std::string ReadTextFile(const std::filesystem::path& file, std::uintmax_t max_bytes) {
  try {
    planner::RequireRegularFile(file.string());  // a FIFO would block the open below
  } catch (const InputError& e) {
    throw InputError(planner::EscapeControl(e.what()));
  }
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(planner::ShownName(file.string()) + ": cannot read the file");
  std::string text;
  char buf[65536];
  // read in blocks, never more than one block past the limit
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<size_t>(in.gcount()));
    if (text.size() > max_bytes) {
      throw InputError(planner::ShownName(file.string()) + ": larger than " +
                       std::to_string(max_bytes) + " bytes");
    }
  }
  if (in.bad()) throw InputError(planner::ShownName(file.string()) + ": cannot read the file");
  return text;
}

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

namespace {

// The one document of `text`; a syntax error becomes an InputError naming line and column.
YamlDocument LoadDocument(const std::string& text, const std::string& file) {
  try {
    return LoadYamlDocument(text);      // not YAML::LoadAll: see yaml_document.h
  } catch (const YAML::Exception& e) {  // ParserException, and DeepRecursion from its guard
    throw InputError(EscapeControl(file + ": line " + std::to_string(e.mark.line + 1) +
                                   ", column " + std::to_string(e.mark.column + 1) +
                                   ": YAML does not parse: " + e.msg));
  }
}

}  // namespace

Field Field::Parse(const std::string& text, const std::string& given) {
  // text parsed without a file name (a test, a tool) still names its source in messages
  const std::string file = planner::ShownName(given);
  auto label = std::make_shared<const std::string>(file);
  const YamlDocument doc = LoadDocument(text, file);
  if (doc.second_document) {
    // a second document would be ignored by a reader that takes the first: refuse it
    throw InputError(EscapeControl(file + ": line " +
                                   std::to_string(doc.second_document->line + 1) +
                                   ": a second YAML document; the file must hold one"));
  }
  const YAML::Node& root = doc.root;  // empty text: a null node
  TreeCheck(file).Walk(root, "", 0);
  return Field(root, "", label);
}

Field Field::Load(const std::filesystem::path& file) {
  return Parse(ReadTextFile(file, kMaxYamlBytes), file.string());
}

void Field::Fail(const std::string& problem) const {
  throw InputError(EscapeControl(*file_ + ": " + (path_.empty() ? "" : path_ + ": ") + problem));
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
  if (!planner::IsPlainDecimal(s, false))
    Fail("expected a finite number, got '" + s + "'" + NotDecimalHint(s));
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || errno == ERANGE || !std::isfinite(v)) {
    Fail("expected a finite number, got '" + s + "'");
  }
  return v;
}

std::int64_t Field::Integer() const {
  if (!node_.IsScalar()) Fail("expected a whole number");
  const std::string& s = node_.Scalar();
  if (!planner::IsPlainDecimal(s, true))
    Fail("expected a whole number, got '" + s + "'" + NotDecimalHint(s));
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (end != s.c_str() + s.size() || errno == ERANGE) {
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
  CheckKeysImpl(known, false);
}

void Field::CheckOnlyKeys(std::initializer_list<std::string_view> known) const {
  CheckKeysImpl(known, true);
}

void Field::CheckKeysImpl(std::initializer_list<std::string_view> known, bool strict) const {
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
    const Field field(kv.second, path_.empty() ? key : path_ + "." + key, file_);
    if (best.empty()) {
      // far from every known key: someone else's annotation, which a scenario allows
      if (!strict) continue;
      std::string list;
      for (const std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      field.Fail("unknown key '" + key + "' (expected one of " + list + ")");
    }
    field.Fail("unknown key '" + key + "' (did you mean '" + std::string(best) + "'?)");
  }
}

}  // namespace ddp::twin
