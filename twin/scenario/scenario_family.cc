#include "twin/scenario/scenario_family.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <map>
#include <set>

#include "planner/core/plain_number.h"
#include "twin/io/input_error.h"
#include "twin/io/number_format.h"
#include "twin/io/safe_name.h"
#include "twin/io/yaml_fields.h"
#include "twin/scenario/scenario.h"
#include "twin/scenario/variant_random.h"

namespace ddp::twin {
namespace {

// The shortest fixed-point text that reads back as v exactly (std::to_chars is specified to
// give it, so the text is the same on every machine).
std::string Shortest(double v) {
  std::array<char, 512> buf{};  // fixed notation of the largest scenario value fits many times
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed);
  std::string s(buf.data(), r.ptr);
  if (s == "-0") s = "0";
  return s;
}

// Digits after the point of a number as written; none for exponent notation.
std::optional<int> DecimalsOf(const std::string& text) {
  if (text.find_first_of("eE") != std::string::npos) return std::nullopt;
  const size_t dot = text.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
}

std::optional<int> MaxDecimals(std::optional<int> a, std::optional<int> b) {
  if (!a || !b) return std::nullopt;
  return std::max(*a, *b);
}

std::string Written(double v, std::optional<int> decimals) {
  return decimals ? FormatFixed(v, *decimals) : Shortest(v);
}

// "agents[0].futures[*].path[0][0]" → steps; nullopt (and why) if it is no such path. [*] is
// kept as the index npos.
constexpr std::size_t kEveryElement = static_cast<std::size_t>(-1);

std::optional<std::vector<FieldStep>> ParsePathText(const std::string& text, std::string* why) {
  std::vector<FieldStep> steps;
  size_t i = 0;
  while (i < text.size()) {
    size_t j = i;
    while (j < text.size() &&
           (std::isalnum(static_cast<unsigned char>(text[j])) != 0 || text[j] == '_')) {
      ++j;
    }
    if (j == i) {
      *why = "expected a key at character " + std::to_string(i + 1);
      return std::nullopt;
    }
    steps.emplace_back(text.substr(i, j - i));
    while (j < text.size() && text[j] == '[') {
      const size_t close = text.find(']', j);
      if (close == std::string::npos) {
        *why = "a '[' without its ']'";
        return std::nullopt;
      }
      const std::string inside = text.substr(j + 1, close - j - 1);
      if (inside == "*") {
        steps.emplace_back(kEveryElement);
      } else {
        const std::optional<std::int64_t> k = planner::ParsePlainInteger(inside);
        if (!k || *k < 0) {
          *why = "'[" + inside + "]' is neither an index nor [*]";
          return std::nullopt;
        }
        steps.emplace_back(static_cast<std::size_t>(*k));
      }
      j = close + 1;
    }
    if (j < text.size() && text[j] != '.') {
      *why = "unexpected '" + std::string(1, text[j]) + "' at character " + std::to_string(j + 1);
      return std::nullopt;
    }
    i = j + 1;
    if (j + 1 == text.size()) {
      *why = "ends with '.'";
      return std::nullopt;
    }
  }
  if (steps.empty()) *why = "is empty";
  if (steps.empty()) return std::nullopt;
  return steps;
}

std::string StepText(const FieldStep& s, bool first) {
  if (const auto* key = std::get_if<std::string>(&s)) return (first ? "" : ".") + *key;
  return "[" + std::to_string(std::get<std::size_t>(s)) + "]";
}

// Every field the steps name in `node` ([*] expanded), each with its concrete steps; fails
// `f` with what is missing.
void Expand(const Field& f, const YAML::Node& node, const std::vector<FieldStep>& steps, size_t at,
            std::vector<FieldStep>& prefix, std::string& path, std::vector<FamilyField>& out) {
  if (at == steps.size()) {
    if (!node.IsScalar()) {
      f.Fail("'" + path + "' is " + (node.IsSequence() ? "a list" : "a mapping") +
             ", not a number: name its elements");
    }
    if (!planner::ParsePlainNumber(node.Scalar())) {
      f.Fail("'" + path + "' is '" + EscapeControl(node.Scalar()) + "', not a number");
    }
    out.push_back({path, prefix, node.Scalar()});
    return;
  }
  const FieldStep& s = steps[at];
  const auto descend = [&](const YAML::Node& child, const FieldStep& concrete) {
    const size_t keep = path.size();
    path += StepText(concrete, at == 0);
    prefix.push_back(concrete);
    Expand(f, child, steps, at + 1, prefix, path, out);
    prefix.pop_back();
    path.resize(keep);
  };
  const std::string here = path.empty() ? "the scenario" : "'" + path + "'";
  if (const auto* key = std::get_if<std::string>(&s)) {
    const YAML::Node child = node.IsMap() ? node[*key] : YAML::Node();
    if (!node.IsMap() || !child.IsDefined() || child.IsNull()) {
      f.Fail("names no field of the scenario: " + here + " has no '" + *key + "'");
    }
    descend(child, s);
    return;
  }
  const std::size_t index = std::get<std::size_t>(s);
  if (!node.IsSequence()) f.Fail("names no field of the scenario: " + here + " is no list");
  if (index == kEveryElement) {
    if (node.size() == 0) f.Fail("names no field of the scenario: " + here + " is empty");
    for (size_t k = 0; k < node.size(); ++k) descend(node[k], k);
    return;
  }
  if (index >= node.size()) {
    f.Fail("names no field of the scenario: " + here + " has " + std::to_string(node.size()) +
           " elements, no [" + std::to_string(index) + "]");
  }
  descend(node[index], s);
}

YAML::Node Walk(YAML::Node node, const std::vector<FieldStep>& steps) {
  for (const FieldStep& s : steps) {
    if (const auto* key = std::get_if<std::string>(&s)) {
      node.reset(node[*key]);
    } else {
      node.reset(node[std::get<std::size_t>(s)]);
    }
  }
  return node;
}

double BaseValue(const FamilyField& f) { return *planner::ParsePlainNumber(f.base_text); }

FamilyMode ParseMode(const Field& f) {
  const std::string m = f.String();
  if (m == "set") return FamilyMode::kSet;
  if (m == "offset") return FamilyMode::kOffset;
  if (m == "prior") return FamilyMode::kPrior;
  f.Fail("must be set, offset or prior, got '" + m + "'");
}

// kPrior: the one field must be agents[i].futures[j].probability of an agent with several
// futures; its siblings are the other futures' probabilities.
void ResolvePrior(const Field& fields, const YAML::Node& base, FamilyParameter& p) {
  const FamilyField& only = p.fields.front();
  const auto& s = only.steps;
  const bool shape = p.fields.size() == 1 && s.size() == 5 && std::get_if<std::string>(&s[0]) &&
                     std::get<std::string>(s[0]) == "agents" && std::get_if<std::string>(&s[2]) &&
                     std::get<std::string>(s[2]) == "futures" && std::get_if<std::string>(&s[4]) &&
                     std::get<std::string>(s[4]) == "probability";
  if (!shape) {
    fields.Fail("a prior names one future's probability, agents[I].futures[J].probability");
  }
  const YAML::Node futures = Walk(base, {s[0], s[1], s[2]});
  double others = 0.0;
  for (size_t k = 0; k < futures.size(); ++k) {
    if (k == std::get<std::size_t>(s[3])) continue;
    std::vector<FieldStep> steps = {s[0], s[1], s[2], k, std::string("probability")};
    std::string path = "agents" + StepText(s[1], false) + ".futures[" + std::to_string(k) + "]";
    const YAML::Node prob = futures[k]["probability"];
    const std::optional<double> v =
        prob.IsScalar() ? planner::ParsePlainNumber(prob.Scalar()) : std::nullopt;
    if (!v) fields.Fail("'" + path + "' has no probability to renormalise");
    others += *v;
    p.siblings.push_back({path + ".probability", std::move(steps), prob.Scalar()});
  }
  if (p.siblings.empty()) fields.Fail("the agent has one future: its probability is 1");
  if (!(others > 0.0)) {
    fields.Fail("the agent's other futures all have probability 0: nothing to renormalise");
  }
}

FamilyParameter ParseParameter(const Field& f, const YAML::Node& base) {
  f.CheckOnlyKeys({"name", "fields", "mode", "min", "max", "step", "choices"});
  FamilyParameter p;
  const Field name = f.Get("name");
  p.name = name.String();
  if (!IsSafeName(p.name)) name.Fail("must be " + std::string(kSafeNameRule));
  if (auto m = f.Find("mode")) p.mode = ParseMode(*m);

  const Field fields = f.Get("fields");
  if (!fields.IsSequence() || fields.Size() == 0) fields.Fail("expected a list of field paths");
  for (size_t i = 0; i < fields.Size(); ++i) {
    const Field one = fields.At(i);
    const std::string text = one.String();
    std::string why;
    const std::optional<std::vector<FieldStep>> steps = ParsePathText(text, &why);
    if (!steps) one.Fail("'" + text + "' is no field path (" + why + ")");
    std::vector<FieldStep> prefix;
    std::string path;
    Expand(one, base, *steps, 0, prefix, path, p.fields);
  }
  if (p.mode == FamilyMode::kPrior) ResolvePrior(fields, base, p);

  const std::optional<Field> choices = f.Find("choices");
  if (choices) {
    for (const char* k : {"min", "max", "step"}) {
      if (f.Find(k)) f.Get(k).Fail("give min and max (and step) or choices, not both");
    }
    if (!choices->IsSequence() || choices->Size() == 0) choices->Fail("expected a list of numbers");
    p.decimals = 0;
    for (size_t i = 0; i < choices->Size(); ++i) {
      p.choices.push_back(choices->At(i).Number());
      p.decimals = MaxDecimals(p.decimals, DecimalsOf(choices->At(i).String()));
    }
    p.min = *std::min_element(p.choices.begin(), p.choices.end());
    p.max = *std::max_element(p.choices.begin(), p.choices.end());
    return p;
  }
  const Field min = f.Get("min");
  const Field max = f.Get("max");
  p.min = min.Number();
  p.max = max.Number();
  if (!(p.min <= p.max)) {
    max.Fail("must be >= min (" + FormatGeneral(p.min, 10) + "), got " + FormatGeneral(p.max, 10));
  }
  if (auto step = f.Find("step")) {
    p.step = step->Number();
    if (!(*p.step > 0.0)) step->Fail("must be > 0, got " + FormatGeneral(*p.step, 10));
    if ((p.max - p.min) / *p.step > static_cast<double>(kMaxFamilyVariants) * 100.0) {
      step->Fail("makes more than " + std::to_string(kMaxFamilyVariants * 100) + " values");
    }
    p.decimals = MaxDecimals(MaxDecimals(DecimalsOf(min.String()), DecimalsOf(max.String())),
                             DecimalsOf(step->String()));
  }
  return p;
}

// The values a parameter can take at its ends: what must keep the scenario valid alone.
std::vector<double> Extremes(const FamilyParameter& p) {
  if (!p.choices.empty()) return p.choices;
  if (!p.step) return {p.min, p.max};
  const double steps = std::floor((p.max - p.min) / *p.step + 1e-9);
  return {p.min, p.min + steps * *p.step};
}

// The parameter's value under the draw's bits.
double DrawValue(const FamilyParameter& p, std::uint64_t bits) {
  if (!p.choices.empty()) return p.choices[PickIndex(bits, p.choices.size())];
  if (!p.step) return UniformIn(bits, p.min, p.max);
  const auto n = static_cast<std::size_t>(std::floor((p.max - p.min) / *p.step + 1e-9)) + 1;
  return p.min + static_cast<double>(PickIndex(bits, n)) * *p.step;
}

// A family error's message without its file label (it is said once, in front).
std::string WithoutLabel(const std::string& message, const std::string& label) {
  const std::string prefix = label + ": ";
  return message.rfind(prefix, 0) == 0 ? message.substr(prefix.size()) : message;
}

}  // namespace

ScenarioFamily ScenarioFamily::Load(const std::filesystem::path& file,
                                    const std::filesystem::path& models_dir) {
  return Parse(ReadTextFile(file, kMaxYamlBytes), file.string(), models_dir);
}

ScenarioFamily ScenarioFamily::Parse(const std::string& text, const std::string& file_label,
                                     const std::filesystem::path& models_dir) {
  // the base: the file as a scenario (its parser passes over the family block)
  const Scenario base = ParseScenario(text, file_label, models_dir);
  const Field root = Field::Parse(text, file_label);
  const Field block = root.Get("family");
  block.CheckOnlyKeys({"parameters"});
  const Field list = block.Get("parameters");
  if (!list.IsSequence() || list.Size() == 0) list.Fail("expected a list of parameters");
  if (list.Size() > kMaxFamilyParameters) {
    list.Fail(std::to_string(list.Size()) + " parameters, more than the limit of " +
              std::to_string(kMaxFamilyParameters));
  }
  ScenarioFamily family;
  family.base_ = YAML::Clone(root.node());
  family.base_.remove("family");
  family.name_ = base.name;
  family.label_ = file_label;
  // one line whatever the file is called: it heads each variant as a comment
  family.source_ = EscapeControl(std::filesystem::path(file_label).filename().string());
  family.models_dir_ = models_dir;

  // each field is one parameter's: two writing it would make one's range meaningless
  std::map<std::string, std::string> owner;
  for (size_t i = 0; i < list.Size(); ++i) {
    const Field item = list.At(i);
    FamilyParameter p = ParseParameter(item, family.base_);
    for (const FamilyParameter& other : family.parameters_) {
      if (other.name == p.name) item.Get("name").Fail("parameter '" + p.name + "' is named twice");
    }
    std::vector<const FamilyField*> touched;
    for (const FamilyField& f : p.fields) touched.push_back(&f);
    for (const FamilyField& f : p.siblings) touched.push_back(&f);
    for (const FamilyField* f : touched) {
      const auto [it, fresh] = owner.emplace(f->path, p.name);
      if (!fresh) {
        item.Get("fields").Fail("'" + f->path + "' is parameter '" + it->second + "''s too");
      }
    }
    family.parameters_.push_back(std::move(p));
  }

  // each bound alone must keep the scenario valid: the error names the bound, and what the
  // scenario's validation says of the field (a scenario limit, a probability, knot order)
  std::vector<std::optional<double>> values(family.parameters_.size());
  for (size_t i = 0; i < family.parameters_.size(); ++i) {
    const FamilyParameter& p = family.parameters_[i];
    const Field item = list.At(i);
    if (p.mode == FamilyMode::kPrior && !(p.min >= 0.0 && p.max <= 1.0)) {
      item.Get(p.choices.empty() ? (p.min < 0.0 ? "min" : "max") : "choices")
          .Fail("a probability must lie in [0, 1], got [" + FormatGeneral(p.min, 10) + ", " +
                FormatGeneral(p.max, 10) + "]");
    }
    const std::vector<double> ends = Extremes(p);
    for (size_t e = 0; e < ends.size(); ++e) {
      values[i] = ends[e];
      std::vector<std::string> written;
      const std::string variant = family.Apply(values, &written);
      try {
        ParseScenario(variant, file_label, models_dir);
      } catch (const InputError& err) {
        const Field at =
            p.choices.empty() ? item.Get(e == 0 ? "min" : "max") : item.Get("choices").At(e);
        at.Fail(written[i] + " makes no valid scenario: " + WithoutLabel(err.what(), file_label));
      }
    }
    values[i].reset();
  }
  return family;
}

std::string ScenarioFamily::Apply(const std::vector<std::optional<double>>& values,
                                  std::vector<std::string>* written,
                                  const std::string& name) const {
  YAML::Node doc = YAML::Clone(base_);
  if (!name.empty()) doc["name"] = name;
  for (size_t i = 0; i < parameters_.size(); ++i) {
    if (!values[i]) continue;
    const FamilyParameter& p = parameters_[i];
    const double v = *values[i];
    const std::string text = Written(v, p.decimals);
    if (written != nullptr) {
      written->resize(parameters_.size());
      (*written)[i] = p.name + "=" + text;
    }
    for (const FamilyField& f : p.fields) {
      YAML::Node node = Walk(doc, f.steps);
      if (p.mode == FamilyMode::kOffset) {
        // the sum in the digits of both (6.75 + 0.1 is 6.85, not 6.8500000000000005)
        node = Written(BaseValue(f) + v, MaxDecimals(p.decimals, DecimalsOf(f.base_text)));
      } else {
        node = text;
      }
    }
    if (p.mode != FamilyMode::kPrior) continue;
    // the others keep their proportions and the sum stays 1 (FORMATS.md §3)
    const double prior = *planner::ParsePlainNumber(text);
    double others = 0.0;
    for (const FamilyField& s : p.siblings) others += BaseValue(s);
    for (const FamilyField& s : p.siblings) {
      Walk(doc, s.steps) = Shortest(BaseValue(s) * (1.0 - prior) / others);
    }
  }
  YAML::Emitter out;
  out << doc;
  return std::string(out.c_str()) + "\n";
}

FamilyVariant ScenarioFamily::Variant(std::uint64_t seed, std::size_t index,
                                      std::size_t count) const {
  const size_t width = std::max<size_t>(4, std::to_string(count - 1).size());
  std::string number = std::to_string(index);
  number.insert(0, width - std::min(width, number.size()), '0');
  FamilyVariant v;
  v.name = name_ + "-" + number;
  std::vector<std::optional<double>> values;
  for (size_t i = 0; i < parameters_.size(); ++i) {
    values.emplace_back(DrawValue(parameters_[i], VariantBits(seed, index, i)));
  }
  // the name made unique the same way as the file: a sweep of the variants keys on it
  const std::string body = Apply(values, &v.values, v.name);
  std::string joined;
  for (const std::string& s : v.values) joined += (joined.empty() ? "" : ", ") + s;
  v.text = "# Generated by `twin generate " + source_ + " --seed " + std::to_string(seed) +
           "`, variant " + std::to_string(index) + ": " + joined + "\n" + body;
  try {
    ParseScenario(v.text, v.name + ".yaml", models_dir_);
  } catch (const InputError& err) {
    throw InputError(label_ + ": variant " + std::to_string(index) + " (" + joined +
                     ") is no valid scenario: " + WithoutLabel(err.what(), v.name + ".yaml"));
  }
  return v;
}

}  // namespace ddp::twin
