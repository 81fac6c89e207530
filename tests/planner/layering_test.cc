// The architecture as a test (README "Layout"): planner/ and bridge/ never include
// MuJoCo (or anything of the twin), bridge/ never includes the planner, and inside planner/ an
// include only runs down the stages, core → geometry → predict → cells → qp → decide →
// control → io → stack; inside twin/ likewise, io → world → scenario → car → sense → episode →
// render → clip → record → sweep → report → cli; inside bridge/, core → transport → vesc →
// link; a *_internal.h header is included only by .cc files (and its own test). Reads the
// source tree, so a new file is checked without listing it.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "tests/test_paths.h"

namespace {

namespace fs = std::filesystem;

const fs::path kRoot = ddp::test::SourceDir();

// stage order inside planner/
const std::map<std::string, int> kStage = {{"core", 0},    {"geometry", 1}, {"predict", 2},
                                           {"cells", 3},   {"qp", 4},       {"decide", 5},
                                           {"control", 6}, {"io", 7},       {"stack", 8}};

// stage order inside twin/ (README "Layout")
const std::map<std::string, int> kTwinStage = {
    {"io", 0},     {"world", 1},   {"scenario", 2}, {"car", 3},  {"calibrate", 4},
    {"sense", 5},  {"episode", 6}, {"render", 7},   {"clip", 8}, {"record", 9},
    {"sweep", 10}, {"report", 11}, {"cli", 12}};

// stage order inside bridge/ (README "Layout")
const std::map<std::string, int> kBridgeStage = {
    {"core", 0}, {"transport", 1}, {"vesc", 2}, {"link", 3}};

struct Include {
  fs::path file;
  int line;
  std::string target;
};

std::vector<Include> IncludesUnder(const fs::path& dir) {
  std::vector<Include> out;
  for (const auto& e : fs::recursive_directory_iterator(kRoot / dir)) {
    const std::string ext = e.path().extension().string();
    if (ext != ".h" && ext != ".cc") continue;
    std::ifstream in(e.path());
    std::string text;
    int n = 0;
    while (std::getline(in, text)) {
      ++n;
      // #include <x> or "x" (std::regex is avoided: GCC 12 warns inside it under ASan)
      const size_t hash = text.find_first_not_of(" \t");
      if (hash == std::string::npos || text[hash] != '#') continue;
      const size_t word = text.find_first_not_of(" \t", hash + 1);
      if (word == std::string::npos || text.compare(word, 7, "include") != 0) continue;
      const size_t open = text.find_first_of("<\"", word + 7);
      if (open == std::string::npos) continue;
      const size_t close = text.find_first_of(">\"", open + 1);
      if (close == std::string::npos) continue;
      out.push_back({e.path(), n, text.substr(open + 1, close - open - 1)});
    }
  }
  return out;
}

// <layer>/<stage>/... (relative to the layer) → the stage's rank, or -1 outside a stage folder
int StageOf(const fs::path& relative_to_layer, const std::map<std::string, int>& stages = kStage) {
  if (std::distance(relative_to_layer.begin(), relative_to_layer.end()) < 2) return -1;
  const auto it = stages.find(relative_to_layer.begin()->string());
  return it == stages.end() ? -1 : it->second;
}

std::string Where(const Include& inc) {
  return fs::relative(inc.file, kRoot).string() + ":" + std::to_string(inc.line) + " includes " +
         inc.target;
}

TEST(Layering, PlannerAndBridgeNeverIncludeMujocoOrTheTwin) {
  for (const char* layer : {"planner", "bridge"}) {
    const std::vector<Include> includes = IncludesUnder(layer);
    ASSERT_FALSE(includes.empty()) << layer;
    for (const Include& inc : includes) {
      EXPECT_EQ(inc.target.rfind("mujoco", 0), std::string::npos) << Where(inc);
      EXPECT_EQ(inc.target.rfind("twin/", 0), std::string::npos) << Where(inc);
      EXPECT_EQ(inc.target.find("GL/"), std::string::npos) << Where(inc);
      EXPECT_EQ(inc.target.find("EGL/"), std::string::npos) << Where(inc);
    }
  }
}

TEST(Layering, BridgeNeverIncludesThePlanner) {
  for (const Include& inc : IncludesUnder("bridge")) {
    EXPECT_EQ(inc.target.rfind("planner/", 0), std::string::npos) << Where(inc);
  }
}

TEST(Layering, PlannerIncludesRunDownTheStages) {
  int checked = 0;
  for (const Include& inc : IncludesUnder("planner")) {
    if (inc.target.rfind("planner/", 0) != 0) continue;
    const int from = StageOf(fs::relative(inc.file, kRoot / "planner"));
    const int to = StageOf(fs::path(inc.target.substr(8)));
    ASSERT_GE(from, 0) << fs::relative(inc.file, kRoot) << " lies outside a stage folder";
    ASSERT_GE(to, 0) << Where(inc) << ": not a stage folder";
    EXPECT_LE(to, from) << Where(inc) << ": runs back up a stage";
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

// Every file under `layer` lies in one of its stage folders and includes of the layer run down
// `stages`; the number of such includes checked.
int CheckEveryFileIsStagedAndRunsDown(const std::string& layer,
                                      const std::map<std::string, int>& stages) {
  int checked = 0;
  const std::string prefix = layer + "/";
  for (const Include& inc : IncludesUnder(layer)) {
    const int from = StageOf(fs::relative(inc.file, kRoot / layer), stages);
    EXPECT_GE(from, 0) << fs::relative(inc.file, kRoot) << " lies outside a stage folder";
    if (from < 0 || inc.target.rfind(prefix, 0) != 0) continue;
    const int to = StageOf(fs::path(inc.target.substr(prefix.size())), stages);
    EXPECT_GE(to, 0) << Where(inc) << ": not a stage folder";
    EXPECT_LE(to, from) << Where(inc) << ": runs back up a stage";
    ++checked;
  }
  return checked;
}

TEST(Layering, TwinIncludesRunDownTheStages) {
  EXPECT_GT(CheckEveryFileIsStagedAndRunsDown("twin", kTwinStage), 50);
}

TEST(Layering, BridgeIncludesRunDownTheStages) {
  EXPECT_GT(CheckEveryFileIsStagedAndRunsDown("bridge", kBridgeStage), 30);
}

TEST(Layering, StageOfKnowsFoldersFromFiles) {
  EXPECT_EQ(StageOf("episode/episode.h", kTwinStage), 6);
  EXPECT_EQ(StageOf("cli/twin_main.cc", kTwinStage), 12);
  EXPECT_EQ(StageOf("episode.h", kTwinStage), -1);  // a file at the layer's top is in no stage
  EXPECT_EQ(StageOf("misc/x.h", kTwinStage), -1);
  EXPECT_EQ(StageOf("qp/qp_solver.h"), 4);
  EXPECT_EQ(StageOf("vesc/vesc_values.h", kBridgeStage), 2);
  EXPECT_EQ(StageOf("vesc_values.h", kBridgeStage), -1);
}

// Drake's convention (STYLE.md): a *_internal.h header holds helpers of its layer's .cc files;
// a public header that included one would make it part of the API.
bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Whether `includer` may include the internal header `target`: a .cc of the layers, or the
// header's own test (tests/<dir>/<name>_test.cc or <name without _internal>_test.cc).
bool MayIncludeInternal(const fs::path& includer, const std::string& target) {
  if (includer.extension() != ".cc") return false;
  const fs::path relative = fs::relative(includer, kRoot);
  if (relative.begin()->string() != "tests") return true;
  const std::string stem = fs::path(target).stem().string();  // "x_internal"
  const std::string own = stem.substr(0, stem.size() - std::string("_internal").size());
  const std::string name = includer.filename().string();
  return name == stem + "_test.cc" || name == own + "_test.cc";
}

TEST(Layering, InternalHeadersAreIncludedOnlyByCcFiles) {
  int checked = 0;
  for (const char* layer : {"planner", "bridge", "twin", "tests"}) {
    for (const Include& inc : IncludesUnder(layer)) {
      if (!EndsWith(inc.target, "_internal.h")) continue;
      EXPECT_TRUE(MayIncludeInternal(inc.file, inc.target)) << Where(inc);
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);  // the rule has something to check (bridge/vesc/vesc_bytes_internal.h)
}

TEST(Layering, MayIncludeInternalKnowsTheOwnTest) {
  const std::string target = "bridge/transport/posix_tty_internal.h";
  EXPECT_TRUE(MayIncludeInternal(kRoot / "bridge/transport/posix_tty.cc", target));
  EXPECT_FALSE(MayIncludeInternal(kRoot / "bridge/transport/pty_transport.h", target));
  EXPECT_TRUE(
      MayIncludeInternal(kRoot / "tests/bridge/transport/posix_tty_internal_test.cc", target));
  EXPECT_TRUE(MayIncludeInternal(kRoot / "tests/bridge/transport/posix_tty_test.cc", target));
  EXPECT_FALSE(MayIncludeInternal(kRoot / "tests/bridge/link/vesc_link_test.cc", target));
  EXPECT_FALSE(MayIncludeInternal(kRoot / "tests/bridge/transport/transport_test_util.h", target));
}

TEST(Layering, OnlyTheIpoptBackendIncludesIpopt) {
  for (const Include& inc : IncludesUnder("planner")) {
    if (inc.target.rfind("Ip", 0) != 0 && inc.target.find("ipopt/") == std::string::npos) continue;
    const std::string file = fs::relative(inc.file, kRoot / "planner").string();
    const bool in_backend = file.rfind("qp/ipopt/", 0) == 0;
    EXPECT_TRUE(in_backend) << Where(inc);
  }
}

}  // namespace
