#pragma once

/// @file
/// Runs a program from a test with an argument vector, never through a shell (issue 18: no
/// std::system anywhere): posix_spawn, stdout and stderr into files, extra environment
/// entries for the child alone. Header-only and free of the project's libraries, so the
/// planner's tests use it as well as the twin's.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

extern char** environ;

namespace ddp::test {

/// A test's command line as words: blanks separate them, '...' quotes (no escapes inside), as
/// a shell reads the arguments the tests write (paths quoted with single quotes). "''" is one
/// empty word.
inline std::vector<std::string> SplitWords(const std::string& line) {
  std::vector<std::string> words;
  std::string word;
  bool in_word = false, quoted = false;
  for (const char c : line) {
    if (quoted) {
      if (c == '\'') {
        quoted = false;
      } else {
        word += c;
      }
    } else if (c == '\'') {
      quoted = in_word = true;
    } else if (c == ' ' || c == '\t' || c == '\n') {
      if (in_word) words.push_back(word);
      word.clear();
      in_word = false;
    } else {
      word += c;
      in_word = true;
    }
  }
  if (quoted) throw std::invalid_argument("SplitWords: unterminated quote in " + line);
  if (in_word) words.push_back(word);
  return words;
}

/// How the child is started.
struct ProgramIo {
  std::filesystem::path out;       ///< its stdout, created or truncated; empty: /dev/null
  std::filesystem::path err;       ///< its stderr likewise
  std::vector<std::string> env;    ///< NAME=VALUE entries replacing or adding to ours
  bool own_process_group = false;  ///< a new process group led by the child (its pid)
};

/// Starts argv[0] (looked up on PATH) with `argv`; its pid. Throws std::runtime_error when it
/// cannot be started.
inline pid_t StartProgram(const std::vector<std::string>& argv, const ProgramIo& io = {}) {
  if (argv.empty()) throw std::invalid_argument("StartProgram: no program");
  std::vector<std::string> env_text;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    bool replaced = false;
    for (const std::string& mine : io.env) {
      const std::string name = mine.substr(0, mine.find('=') + 1);
      replaced = replaced || entry.rfind(name, 0) == 0;
    }
    if (!replaced) env_text.push_back(entry);
  }
  env_text.insert(env_text.end(), io.env.begin(), io.env.end());
  std::vector<char*> args, env;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  for (const std::string& e : env_text) env.push_back(const_cast<char*>(e.c_str()));
  env.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, io.out.empty() ? "/dev/null" : io.out.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, io.err.empty() ? "/dev/null" : io.err.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // the stop signals as a shell would give them (a test runner may ignore or block them)
  sigset_t defaults, none;
  sigemptyset(&defaults);
  sigemptyset(&none);
  for (const int signo : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE}) sigaddset(&defaults, signo);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setsigmask(&attr, &none);
  short flags = POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK;
  if (io.own_process_group) {
    flags |= POSIX_SPAWN_SETPGROUP;
    posix_spawnattr_setpgroup(&attr, 0);
  }
  posix_spawnattr_setflags(&attr, flags);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, args[0], &actions, &attr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) throw std::runtime_error(argv[0] + ": cannot start: " + std::strerror(rc));
  return pid;
}

/// Waits for a child: its exit status, 128 + the signal that ended it, -1 if it cannot.
inline int WaitProgram(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// StartProgram, then WaitProgram.
inline int RunProgram(const std::vector<std::string>& argv, const ProgramIo& io = {}) {
  return WaitProgram(StartProgram(argv, io));
}

/// The processes of process group `pgid` (zombies too), from /proc: after a command started
/// with own_process_group has ended and been waited for, any left is an orphan it did not
/// stop and reap (an ffmpeg, a worker).
inline std::vector<pid_t> ProcessesInGroup(pid_t pgid) {
  std::vector<pid_t> found;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(e.path() / "stat");
    std::string stat;
    std::getline(in, stat);
    const size_t close = stat.rfind(')');  // the command name may hold blanks and ')'
    if (close == std::string::npos) continue;
    std::istringstream fields(stat.substr(close + 1));
    std::string state;
    long ppid = 0, group = 0;
    fields >> state >> ppid >> group;
    if (group == pgid) found.push_back(static_cast<pid_t>(std::stol(name)));
  }
  return found;
}

/// Polls `ready` every 20 ms for up to `seconds`: whether it became true.
template <typename Ready>
bool WaitFor(Ready ready, double seconds) {
  for (int i = 0; i < static_cast<int>(seconds * 50); ++i) {
    if (ready()) return true;
    ::usleep(20000);
  }
  return ready();
}

/// The names in `dir` that hold `part` (e.g. ".tmp-": the temporaries of twin/io/output_files
/// and of the encoder).
inline std::vector<std::string> NamesHolding(const std::filesystem::path& dir,
                                             const std::string& part) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.find(part) != std::string::npos) names.push_back(name);
  }
  return names;
}

/// What became of a command stopped by a signal (StopWhen).
struct StoppedRun {
  bool was_ready = false;   ///< `ready` held before the command ended by itself
  bool exited = false;      ///< it exited (rather than the signal ending it unhandled)
  int status = -1;          ///< its exit status (128 + N when signal N ended it)
  std::vector<pid_t> left;  ///< processes of its group still there after it was waited for
};

/// Starts argv in a process group of its own (stdout and stderr into `io`'s files), waits up to
/// `seconds` for `ready(pid)` (e.g. a temporary or a child exists), then sends `signo` to the
/// command alone — not its group: stopping its children is its job — and waits for it.
template <typename Ready>
StoppedRun StopWhen(const std::vector<std::string>& argv, ProgramIo io, Ready ready, int signo,
                    double seconds = 60.0) {
  io.own_process_group = true;
  const pid_t pid = StartProgram(argv, io);
  StoppedRun run;
  run.was_ready = WaitFor([&] { return ready(pid); }, seconds);
  ::kill(pid, signo);
  int raw = 0;
  while (::waitpid(pid, &raw, 0) < 0 && errno == EINTR) {
  }
  run.exited = WIFEXITED(raw);
  run.status = run.exited ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  // a child it killed is reaped before it exits; allow an orphan's exit no time at all
  run.left = ProcessesInGroup(pid);
  for (const pid_t p : run.left) ::kill(p, SIGKILL);  // do not leave them to the next test
  return run;
}

/// The whole text of a file ("" if missing).
inline std::string FileText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace ddp::test
