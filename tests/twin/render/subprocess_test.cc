// Spawning a helper program without a shell (twin/render/subprocess.h): the argument vector
// reaches the child byte for byte, the exit status comes back, the working directory and the
// streams are set, and a program that cannot start is an exception naming it.

#include "twin/render/subprocess.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "tests/temp_dir_test.h"

namespace ddp::twin::render {
namespace {

namespace fs = std::filesystem;

class SubprocessTest : public test::TempDirTest {
 protected:
  SubprocessTest() : TempDirTest("subprocess") {}

  // runs args with stdout into a file of dir_: {exit status, what it printed}
  std::pair<int, std::string> Output(const std::vector<std::string>& args,
                                     SpawnOptions options = {}) {
    const fs::path out = dir_ / "stdout.txt";
    const int fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    EXPECT_GE(fd, 0);
    options.stdout_fd = fd;
    const int rc = RunProgram(args, options);
    ::close(fd);
    std::ifstream in(out);
    std::stringstream s;
    s << in.rdbuf();
    return {rc, s.str()};
  }
};

TEST_F(SubprocessTest, TheArgumentsReachTheChildVerbatim) {
  // what a shell would split, expand or run stays one argument each
  const std::vector<std::string> words = {"a b",         "it's",      "\"quoted\"", "$(touch X)",
                                          "`touch X`;x", "; touch X", "*",          ""};
  std::vector<std::string> args = {"printf", "[%s]\\n"};
  args.insert(args.end(), words.begin(), words.end());
  SpawnOptions here;
  here.working_dir = dir_;
  const auto [rc, out] = Output(args, here);
  EXPECT_EQ(rc, 0);
  std::string expected;
  for (const std::string& w : words) expected += "[" + w + "]\n";
  EXPECT_EQ(out, expected);
  EXPECT_FALSE(fs::exists(dir_ / "X"));
}

TEST_F(SubprocessTest, TheExitStatusComesBack) {
  EXPECT_EQ(RunProgram({"true"}), 0);
  EXPECT_EQ(RunProgram({"false"}), 1);
  EXPECT_EQ(RunProgram({"ls", (dir_ / "missing").string()}), 2);
  // a child ended by a signal: 128 + the signal
  const pid_t pid = Spawn({"sleep", "30"});
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  EXPECT_EQ(WaitExit(pid), 128 + SIGKILL);
  EXPECT_EQ(WaitExit(pid), -1);  // already reaped
}

TEST_F(SubprocessTest, RunsInItsWorkingDirectoryWithStderrInAFile) {
  SpawnOptions o;
  o.working_dir = dir_;
  EXPECT_EQ(Output({"pwd", "-P"}, o).second, fs::canonical(dir_).string() + "\n");
  // the stderr file is the caller's path, opened before the child changes directory
  o.stderr_file = dir_ / "err.txt";
  EXPECT_EQ(RunProgram({"ls", "no_such_file"}, o), 2);
  std::ifstream err(dir_ / "err.txt");
  std::string line;
  std::getline(err, line);
  EXPECT_NE(line.find("no_such_file"), std::string::npos) << line;
}

TEST_F(SubprocessTest, StdinComesFromTheGivenDescriptorElseDevNull) {
  int fds[2];
  ASSERT_EQ(::pipe2(fds, O_CLOEXEC), 0);
  ASSERT_EQ(::write(fds[1], "piped\n", 6), 6);
  ::close(fds[1]);
  SpawnOptions o;
  o.stdin_fd = fds[0];
  EXPECT_EQ(Output({"cat"}, o).second, "piped\n");
  ::close(fds[0]);
  EXPECT_EQ(Output({"cat"}).second, "");
}

TEST_F(SubprocessTest, AProgramThatCannotStartIsNamed) {
  try {
    Spawn({"ddplan_no_such_program", "x"});
    FAIL() << "no throw";
  } catch (const SpawnError& e) {
    EXPECT_EQ(std::string(e.what()),
              "ddplan_no_such_program cannot be started: No such file or directory");
  }
  EXPECT_THROW(RunProgram({(dir_ / "missing").string()}), SpawnError);
  std::ofstream(dir_ / "not_executable") << "data\n";
  EXPECT_THROW(RunProgram({(dir_ / "not_executable").string()}), SpawnError);
  SpawnOptions nowhere;
  nowhere.working_dir = dir_ / "missing";
  EXPECT_THROW(RunProgram({"true"}, nowhere), SpawnError);
  EXPECT_THROW(Spawn({}), std::invalid_argument);
}

TEST_F(SubprocessTest, FindOnPathTakesTheFirstExecutable) {
  const char* path = std::getenv("PATH");
  const std::string old = path ? path : "";
  fs::create_directories(dir_ / "a");
  fs::create_directories(dir_ / "b");
  std::ofstream(dir_ / "a" / "tool") << "data\n";  // not executable: skipped
  std::ofstream(dir_ / "b" / "tool") << "#!/bin/true\n";
  fs::permissions(dir_ / "b" / "tool", fs::perms::owner_all);
  ::setenv("PATH", ((dir_ / "a").string() + ":" + (dir_ / "b").string()).c_str(), 1);
  EXPECT_EQ(FindOnPath("tool"), dir_ / "b" / "tool");
  EXPECT_EQ(FindOnPath("ddplan_no_such_program"), fs::path());
  ::setenv("PATH", old.c_str(), 1);
}

}  // namespace
}  // namespace ddp::twin::render
