#pragma once

// Runs build/bin/twin from a test, capturing its exit status, stdout and stderr (the twin CLI
// tests and the clip CLI tests share it).

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include "tests/test_paths.h"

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

/// Runs `env twin args` through the shell (`env`, e.g. "PATH=/x", applies to twin alone),
/// with stdout and stderr captured in files under `dir`.
inline CliRun RunTwin(const std::string& args, const std::filesystem::path& dir,
                      const std::string& env = "") {
  const std::filesystem::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = env + " " + Quote(ddp::test::BinDir() / "twin") + " " +
                          args + " >" + Quote(out) + " 2>" + Quote(err);
  const int raw = std::system(cmd.c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, ReadAll(out), ReadAll(err)};
}

}  // namespace ddp::twin::testing
