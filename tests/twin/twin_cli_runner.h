#pragma once

// Runs build/bin/twin from a test, capturing its exit status, stdout and stderr (the twin CLI
// tests and the clip CLI tests share it). No shell: the arguments are split into words as a
// shell would (tests/spawn_program.h) and twin is spawned with them.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

#include "tests/spawn_program.h"
#include "tests/test_paths.h"
#include "tests/twin/crossing_scenario.h"

namespace ddp::twin::testing {

inline std::string ReadAll(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The path in single quotes, for a shell command line.
inline std::string Quote(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs twin with `args` (words as a shell splits them: blanks, '...' quotes) and `env`
/// (e.g. "PATH=/x", entries separated by blanks, for twin alone), with stdout and stderr
/// captured in files under `dir`. The status is 128 + N when signal N ended it.
inline CliRun RunTwin(const std::string& args, const std::filesystem::path& dir,
                      const std::string& env = "") {
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  std::vector<std::string> argv = {(ddp::test::BinDir() / "twin").string()};
  for (std::string& w : ddp::test::SplitWords(args)) argv.push_back(std::move(w));
  const int status = ddp::test::RunProgram(argv, {out, err, ddp::test::SplitWords(env), false});
  return {status, ReadAll(out), ReadAll(err)};
}

/// A fixture of CLI tests: the test's own folder (`prefix` + the test's name + the pid) with
/// crossing.yaml (the 1 s crossing scenario named `scenario_name`, truth crosses) and an empty
/// out/, removed after the test.
class CrossingFolderTest : public ::testing::Test {
 protected:
  CrossingFolderTest(std::string prefix, std::string scenario_name)
      : prefix_(std::move(prefix)), scenario_name_(std::move(scenario_name)) {}
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::path(::testing::TempDir()) /
           (prefix_ + std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "out");
    scenario_ = dir_ / "crossing.yaml";
    std::ofstream(scenario_) << CrossingScenarioYaml(scenario_name_, "1.0", "crosses");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // runs build/bin/twin with args; `env` (e.g. "PATH=/x") applies to twin alone
  CliRun Twin(const std::string& args, const std::string& env = "") {
    return RunTwin(args, dir_, env);
  }
  std::filesystem::path Out(const std::string& name) const { return dir_ / "out" / name; }
  bool OutEmpty() const { return std::filesystem::is_empty(dir_ / "out"); }

  std::string prefix_, scenario_name_;
  std::filesystem::path dir_, scenario_;
};

}  // namespace ddp::twin::testing
