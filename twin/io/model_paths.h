#pragma once

/// @file
/// Where the project's models/ live: found relative to the running binary, so build/bin/twin
/// (and build/bin/twin_tests) work from any working directory (FORMATS.md §3).

#include <filesystem>
#include <string>

namespace ddp::twin {

/// The models/ directory: <dir of /proc/self/exe>/../../models if that holds car.xml, else the
/// source tree's models/ (compile-time DDPLAN_SOURCE_DIR). Throws std::runtime_error naming
/// both places if neither holds car.xml.
std::filesystem::path ModelsDir();

/// models_dir/scenes/<scene>.xml. Throws std::invalid_argument if the name is not a plain
/// identifier ([A-Za-z0-9_-]+) or the file does not exist; the message lists the scenes there.
std::filesystem::path ScenePath(const std::filesystem::path& models_dir, const std::string& scene);

}  // namespace ddp::twin
