#pragma once

/// @file
/// Reading YAML input (scenarios, car calibration) once at the edge, with errors that name the
/// file and the field: "pedestrian_may_cross.yaml: agents[0].futures[1].path: needs at least
/// two points". Unknown keys are ignored unless they look like misspellings of known ones.
///
/// Strict where YAML is lenient: one document per file, no key twice in a mapping, numbers in
/// plain decimal (no hexadecimal, octal, binary or leading zeros, no .inf/.nan), a bounded
/// nesting depth and node count (aliases cannot expand a small file into a huge tree), and
/// messages that stay on one line whatever the input holds (control characters escaped).

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "planner/core/escape_control.h"
#include "twin/io/input_error.h"

namespace ddp::twin {

/// Deepest nesting of mappings and lists a YAML input may have.
inline constexpr int kMaxYamlDepth = 64;
/// Most values (scalars, lists, mappings; an alias counts each time it is used) in one input.
inline constexpr long kMaxYamlNodes = 1'000'000;
/// Largest YAML file Field::Load (and LoadScenario) reads, in bytes.
inline constexpr std::uintmax_t kMaxYamlBytes = 1 << 20;

/// The text with every control character (and DEL) written as an escape: the planner's one
/// helper (planner/core/escape_control.h), used by every message the twin builds from input.
using planner::EscapeControl;

/// Reads at most max_bytes of a file; more is an InputError "file: larger than N bytes", an
/// unreadable file "file: cannot read the file". Works on pipes and devices (/dev/zero).
std::string ReadTextFile(const std::filesystem::path& file, std::uintmax_t max_bytes);

/// Optimal-string-alignment edit distance (insertions, deletions, substitutions and adjacent
/// transpositions each cost 1).
int EditDistance(std::string_view a, std::string_view b);

/// A YAML node together with the path of keys and indices that reached it.
class Field final {
 public:
  /// Parses a whole document; a syntax error becomes InputError with the line and column, and
  /// so do a second document, a key given twice in one mapping, nesting deeper than
  /// kMaxYamlDepth and more than kMaxYamlNodes values.
  static Field Parse(const std::string& text, const std::string& file);
  /// Reads (at most kMaxYamlBytes) and parses a file; an unreadable or larger file becomes
  /// InputError.
  static Field Load(const std::filesystem::path& file);

  /// Throws InputError "file: path: problem" (or "file: problem" at the root), control
  /// characters escaped.
  [[noreturn]] void Fail(const std::string& problem) const;

  /// The value under key of this map; missing (or null) → InputError "path.key: missing".
  Field Get(const std::string& key) const;
  /// The value under key, or nullopt when absent or null.
  std::optional<Field> Find(const std::string& key) const;
  /// Element i of this sequence.
  Field At(size_t i) const;
  /// Number of elements of this sequence (InputError unless it is one).
  size_t Size() const;

  bool IsMap() const { return node_.IsMap(); }
  bool IsSequence() const { return node_.IsSequence(); }
  bool IsScalar() const { return node_.IsScalar(); }

  /// A finite number in decimal notation (-1.5, 2, 3e-2, .5); anything else (text, .inf,
  /// 0x10, 010, 1e400) → InputError "expected a ... number".
  double Number() const;
  /// A whole number in decimal notation without leading zeros.
  std::int64_t Integer() const;
  /// true / false.
  bool Bool() const;
  /// A scalar as text.
  std::string String() const;
  /// This must be a map; each key not in known is an error if it is within edit distance 2 of
  /// a known key ("did you mean"), and ignored otherwise.
  void CheckKeys(std::initializer_list<std::string_view> known) const;
  /// This must be a map whose every key is in known: for files whose every key has a
  /// meaning (models/car.yaml), an unknown key is an error ("did you mean" when one is close).
  void CheckOnlyKeys(std::initializer_list<std::string_view> known) const;

  /// Dotted path of this field ("" at the root).
  const std::string& path() const { return path_; }
  /// The file label used in messages.
  const std::string& file() const { return *file_; }
  /// The underlying node.
  const YAML::Node& node() const { return node_; }

 private:
  Field(const YAML::Node& node, std::string path, std::shared_ptr<const std::string> file)
      : node_(node), path_(std::move(path)), file_(std::move(file)) {}
  void RequireMap() const;
  void CheckKeysImpl(std::initializer_list<std::string_view> known, bool strict) const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const std::string> file_;
};

}  // namespace ddp::twin
