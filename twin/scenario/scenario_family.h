#pragma once

/// @file
/// A scenario family (models/scenarios/README.md, "Scenario families"; FORMATS.md §3): a
/// scenario file with a `family:` block of parameters, each drawing one number per variant
/// and writing it into named fields of the scenario (set, offset, or a prior renormalised
/// over the agent's futures). The scenario without the block is the base: it must itself be
/// valid (so `twin sweep FAMILY.yaml` runs it). Every range is checked when the family is
/// read: its fields exist and are numbers, its bounds are finite and ordered, and each bound
/// alone keeps the scenario valid (within twin/scenario/scenario_limits.h); each variant is
/// then validated again as a whole. Errors name the file and the field path.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace ddp::twin {

/// Most parameters in one family and most variants one `twin generate` writes.
inline constexpr std::size_t kMaxFamilyParameters = 64;
inline constexpr std::size_t kMaxFamilyVariants = 10000;

/// How a parameter's drawn value changes its fields.
enum class FamilyMode {
  kSet,     ///< each field becomes the value
  kOffset,  ///< the value is added to each field's own number
  kPrior,   ///< one future's probability becomes the value; its agent's others scale to sum 1
};

/// One step of a resolved field path: a mapping key or a list index.
using FieldStep = std::variant<std::string, std::size_t>;

/// A field a parameter writes, resolved against the base scenario.
struct FamilyField {
  std::string path;              ///< "agents[0].futures[1].speed[2][0]"
  std::vector<FieldStep> steps;  ///< the same, step by step
  std::string base_text;         ///< its number as the base scenario writes it
};

/// One parameter of the family block.
struct FamilyParameter {
  std::string name;
  FamilyMode mode = FamilyMode::kSet;
  std::vector<FamilyField> fields;  ///< every field its paths name ([*] expanded)
  double min = 0.0;
  double max = 0.0;
  std::optional<double> step;   ///< values min + k·step ≤ max, each as likely
  std::vector<double> choices;  ///< or one of these, each as likely (then min, max unused)
  /// Digits after the point its values are written with (those of its bounds, step or
  /// choices as written); none: the drawn double in full (shortest text that reads back).
  std::optional<int> decimals;
  /// kPrior: the agent's other futures' probability fields, which are rescaled.
  std::vector<FamilyField> siblings;
};

/// One generated scenario.
struct FamilyVariant {
  std::string name;  ///< the family's name + "-" + the zero-padded index: its file's stem too
  std::string text;  ///< the scenario file, validated
  /// Each parameter's value as written ("ped_start=6.85").
  std::vector<std::string> values;
};

/// A validated family.
class ScenarioFamily final {
 public:
  /// Reads and validates a family file (InputError "file: field: problem"); scenes are looked
  /// up in models_dir/scenes.
  static ScenarioFamily Load(const std::filesystem::path& file,
                             const std::filesystem::path& models_dir);
  /// Validates family text; file_label names it in errors.
  static ScenarioFamily Parse(const std::string& text, const std::string& file_label,
                              const std::filesystem::path& models_dir);

  /// The base scenario's name.
  const std::string& name() const { return name_; }
  const std::vector<FamilyParameter>& parameters() const { return parameters_; }

  /// Variant `index` of a set of `count` under `seed` (index < count ≤ kMaxFamilyVariants; the
  /// count only sets the width of the index in its name). A pure function of the family's
  /// content and (seed, index). Throws InputError naming the variant and its parameter values
  /// when the combination is no valid scenario.
  FamilyVariant Variant(std::uint64_t seed, std::size_t index, std::size_t count) const;

 private:
  ScenarioFamily() = default;
  // The base scenario with each parameter at the value given (none: the base's own) and the
  // name given (empty: the base's), as text without the family block; each parameter's value
  // as written ("name=6.85") goes to `written` when given.
  std::string Apply(const std::vector<std::optional<double>>& values,
                    std::vector<std::string>* written, const std::string& name = {}) const;

  YAML::Node base_;  // the file's root without the family block
  std::string name_;
  std::string label_;   // the file in messages
  std::string source_;  // the file's name only, for the variants' header
  std::filesystem::path models_dir_;
  std::vector<FamilyParameter> parameters_;
};

}  // namespace ddp::twin
