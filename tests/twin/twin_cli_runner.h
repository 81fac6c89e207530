#pragma once

// Runs build/bin/twin from a test, capturing its exit status, stdout and stderr (the twin CLI
// tests and the clip CLI tests share it). No shell: the arguments are split into words as a
// shell would (tests/spawn_program.h) and twin is spawned with them.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/spawn_program.h"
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

}  // namespace ddp::twin::testing
