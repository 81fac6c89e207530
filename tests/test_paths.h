#pragma once

/// @file
/// Where the tests find the source tree (models/, the fuzz corpora) and the built binaries
/// (`plan`, `twin`). Defined in one object only, so no other test object depends on the
/// clone's location.

#include <filesystem>

namespace ddp::test {

/// The project's source root (the folder with models/).
std::filesystem::path SourceDir();

/// The build's bin/ folder (plan, twin, render_probe).
std::filesystem::path BinDir();

}  // namespace ddp::test
