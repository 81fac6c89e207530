#include "twin/scenario/generate_command.h"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <system_error>
#include <vector>

#include "planner/core/plain_number.h"
#include "twin/io/input_error.h"
#include "twin/io/model_paths.h"
#include "twin/io/output_files.h"
#include "twin/io/safe_name.h"
#include "twin/scenario/scenario_family.h"

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void Bad(const std::string& option, const std::string& value, const std::string& why) {
  throw InputError(option + ": '" + value + "': " + why);
}

std::uint64_t Whole(const std::string& option, const std::string& text, std::int64_t lo,
                    std::int64_t hi) {
  const std::optional<std::int64_t> v = planner::ParsePlainInteger(text);  // plain decimal
  if (!v || *v < lo || *v > hi) {
    Bad(option, text, "must be a whole number from " + std::to_string(lo) + " to " +
                          std::to_string(hi));
  }
  return static_cast<std::uint64_t>(*v);
}

// --out: a new directory in an existing folder, or an empty one, so the variants never mix
// with (or replace) other scenarios. Made once everything is generated; removed again if
// still empty when the command does not finish.
class NewOutFolder final {
 public:
  static void Check(const std::string& out) {
    if (out.empty()) throw InputError("--out: required; a new or empty directory");
    const fs::path dir(out);
    std::error_code ec;
    if (fs::exists(dir, ec)) {
      if (!fs::is_directory(dir, ec)) Bad("--out", out, "exists and is not a directory");
      if (!fs::is_empty(dir, ec)) Bad("--out", out, "is not empty");
    } else if (!fs::is_directory(fs::absolute(dir).parent_path(), ec)) {
      Bad("--out", out, "its parent directory does not exist");
    }
  }
  explicit NewOutFolder(const std::string& out) : dir_(out) {
    std::error_code ec;
    if (fs::is_directory(dir_, ec)) return;
    if (!fs::create_directory(dir_, ec) || ec) Bad("--out", out, "cannot create it");
    made_ = true;
  }
  ~NewOutFolder() {
    std::error_code ec;
    if (made_ && !kept_ && fs::is_empty(dir_, ec)) fs::remove(dir_, ec);
  }
  NewOutFolder(const NewOutFolder&) = delete;
  NewOutFolder& operator=(const NewOutFolder&) = delete;
  void Keep() { kept_ = true; }

 private:
  fs::path dir_;
  bool made_ = false;
  bool kept_ = false;
};

}  // namespace

int RunGenerate(const GenerateRequest& req, std::ostream& out) {
  if (req.count.empty()) throw InputError("--count: required; how many variants to write");
  const auto count = static_cast<std::size_t>(
      Whole("--count", req.count, 1, static_cast<std::int64_t>(kMaxFamilyVariants)));
  const std::uint64_t seed = Whole("--seed", req.seed, 0, INT64_MAX);
  NewOutFolder::Check(req.out);
  const fs::path dir(req.out);
  OutputFiles outputs;
  outputs.Container("--out", dir);
  outputs.AddInput("the family file", req.family);
  const ScenarioFamily family = ScenarioFamily::Load(req.family, ModelsDir());

  // every variant made and validated before any file
  std::vector<FamilyVariant> variants;
  variants.reserve(count);
  for (std::size_t i = 0; i < count; ++i) variants.push_back(family.Variant(seed, i, count));
  std::optional<NewOutFolder> made;
  made.emplace(req.out);
  std::vector<fs::path> files;
  for (const FamilyVariant& v : variants) {
    files.push_back(PathInside(dir, v.name + ".yaml"));  // a safe name: one entry of DIR
    outputs.Add("--out (" + v.name + ".yaml)", files.back());
  }
  outputs.Begin();
  for (const FamilyVariant& v : variants) outputs.Stream("--out (" + v.name + ".yaml)") << v.text;
  outputs.Commit();
  made->Keep();
  out << "wrote " << count << " variant(s) of " << family.name() << " to " << dir.string()
      << " (seed " << seed << ")\n";
  return 0;
}

}  // namespace ddp::twin
