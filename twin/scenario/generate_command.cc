#include "twin/scenario/generate_command.h"

#include <cstdint>
#include <filesystem>
#include <fstream>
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
    Bad(option, text,
        "must be a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
  }
  return static_cast<std::uint64_t>(*v);
}

}  // namespace

int RunGenerate(const GenerateRequest& req, std::ostream& out) {
  if (req.count.empty()) throw InputError("--count: required; how many variants to write");
  const auto count = static_cast<std::size_t>(
      Whole("--count", req.count, 1, static_cast<std::int64_t>(kMaxFamilyVariants)));
  const std::uint64_t seed = Whole("--seed", req.seed, 0, INT64_MAX);
  if (req.out.empty()) throw InputError("--out: required; a new or empty directory");
  // a new or an empty folder, so the variants never mix with (or replace) other scenarios;
  // its kind and parent are checked by AddDirectory below
  std::error_code ec;
  if (fs::is_directory(req.out, ec) && !fs::is_empty(req.out, ec)) {
    Bad("--out", req.out, "is not empty");
  }
  const fs::path dir(req.out);
  OutputFiles outputs;
  // the whole folder all or nothing: filled as a staging folder beside it, renamed onto it
  outputs.AddDirectory("--out", dir);
  outputs.AddInput("the family file", req.family);
  const ScenarioFamily family = ScenarioFamily::Load(req.family, ModelsDir());

  // every variant made and validated before any file
  std::vector<FamilyVariant> variants;
  variants.reserve(count);
  for (std::size_t i = 0; i < count; ++i) variants.push_back(family.Variant(seed, i, count));
  outputs.Begin();
  const fs::path staging = outputs.TemporaryOf("--out");
  for (const FamilyVariant& v : variants) {
    const fs::path file = PathInside(staging, v.name + ".yaml");  // a safe name: one entry
    std::ofstream stream(file, std::ios::binary);
    stream << v.text;
    stream.close();
    if (!stream) {
      throw OutputWriteError("--out: cannot write " + (dir / file.filename()).string());
    }
  }
  outputs.Commit();
  out << "wrote " << count << " variant(s) of " << family.name() << " to " << dir.string()
      << " (seed " << seed << ")\n";
  return 0;
}

}  // namespace ddp::twin
