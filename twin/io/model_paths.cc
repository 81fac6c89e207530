#include "twin/io/model_paths.h"

#include <algorithm>
#include <stdexcept>
#include <system_error>
#include <vector>

namespace ddp::twin {

std::filesystem::path ModelsDir() {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  fs::path beside_binary;
  if (!ec) {
    beside_binary = (exe.parent_path() / ".." / ".." / "models").lexically_normal();
    if (fs::exists(beside_binary / "car.xml", ec)) return beside_binary;
  }
  fs::path source = fs::path(DDPLAN_SOURCE_DIR) / "models";
  if (fs::exists(source / "car.xml", ec)) return source;
  throw std::runtime_error(
      "cannot find the models directory (car.xml) at " +
      (beside_binary.empty() ? std::string("<no /proc/self/exe>") : beside_binary.string()) +
      " or " + source.string());
}

std::filesystem::path ScenePath(const std::filesystem::path& models_dir, const std::string& scene) {
  namespace fs = std::filesystem;
  const bool plain = !scene.empty() && std::all_of(scene.begin(), scene.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  });
  if (!plain) throw std::invalid_argument("scene '" + scene + "' is not a plain name");
  fs::path file = models_dir / "scenes" / (scene + ".xml");
  std::error_code ec;
  if (fs::is_regular_file(file, ec)) return file;
  std::vector<std::string> known;
  for (const auto& entry : fs::directory_iterator(models_dir / "scenes", ec)) {
    if (entry.path().extension() == ".xml") known.push_back(entry.path().stem().string());
  }
  std::sort(known.begin(), known.end());
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  throw std::invalid_argument("scene '" + scene + "' does not exist (no " + file.string() +
                              "; known scenes: " + (list.empty() ? "none" : list) + ")");
}

}  // namespace ddp::twin
