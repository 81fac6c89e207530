#pragma once

// What the merge tests (tests/twin/report/report_merge_test.cc, sweep_merge_test.cc) share:
// a fresh folder per test, runs without their wall-clock fields, the ids a manifest lists.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace ddp::twin::testing {

/// TempDir()/PREFIX_TEST_PID, made empty.
inline std::filesystem::path FreshTestDir(const std::string& prefix) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) /
      (prefix + "_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// A runs.json or sweep --json array without wall_time_s and plan_ms (the wall clock).
inline nlohmann::json RunsWithoutWallClock(nlohmann::json runs) {
  for (nlohmann::json& r : runs) {
    r.erase("wall_time_s");
    r.erase("plan_ms");
  }
  return runs;
}

/// "twin COMMAND merge OPTION OUT EXTRA SHARD..." as RunTwin takes it: COMMAND_OPTION is
/// "report merge --out " or "sweep merge --json ".
inline std::string MergeArgs(const std::string& command_option, const std::filesystem::path& out,
                             const std::vector<std::filesystem::path>& shards,
                             const std::string& extra) {
  std::string args = command_option + "'" + out.string() + "' " + extra;
  for (const std::filesystem::path& s : shards) args += " '" + s.string() + "'";
  return args;
}

/// The ids of a `--manifest` listing (its first column, the comment and header lines skipped).
inline std::vector<std::string> ManifestIds(const std::string& listing) {
  std::vector<std::string> ids;
  std::istringstream lines(listing);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("id\t", 0) == 0) continue;
    ids.push_back(line.substr(0, line.find('\t')));
  }
  return ids;
}

}  // namespace ddp::twin::testing
