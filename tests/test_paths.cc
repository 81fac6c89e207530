#include "tests/test_paths.h"

namespace ddp::test {

std::filesystem::path SourceDir() { return DDPLAN_SOURCE_DIR; }

std::filesystem::path BinDir() { return DDPLAN_BIN_DIR; }

}  // namespace ddp::test
