#pragma once

/// @file
/// Running a helper program (ffmpeg, gnuplot) without a shell: the program and its arguments
/// reach the child as an argument vector, so no byte of a path or a name is ever read as a
/// command, and its working directory is set by path, never by `cd`. It lies in ddplan_render
/// (the MP4 encoder spawns ffmpeg) so that ddplan_twin, which links it, uses the same helper
/// (the report's plots spawn gnuplot).

#include <sys/types.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace ddp::twin::render {

/// A program could not be started (not found, not executable, no such working directory or
/// stderr file); the message names the program and the reason.
class SpawnError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Where a child's standard streams go and where it runs.
struct SpawnOptions {
  int stdin_fd = -1;                  ///< duplicated onto the child's stdin; -1: /dev/null
  int stdout_fd = -1;                 ///< duplicated onto its stdout; -1: /dev/null
  std::filesystem::path stderr_file;  ///< created or truncated for its stderr; empty: /dev/null
  std::filesystem::path working_dir;  ///< its working directory; empty: the caller's
};

/// The first `name` in a folder of PATH (/usr/local/bin:/usr/bin:/bin when PATH is unset) that
/// can be executed; empty when there is none.
std::filesystem::path FindOnPath(const std::string& name);

/// Starts args[0] with the argument vector `args` (a name without '/' is looked up on PATH)
/// and returns its pid. The stderr file is opened relative to the caller's directory, before
/// the child changes to working_dir. Throws std::invalid_argument for empty args, SpawnError
/// when the program cannot be started.
pid_t Spawn(const std::vector<std::string>& args, const SpawnOptions& options = {});

/// Waits for a child (retrying on EINTR): its exit status, 128 + the signal that ended it, or
/// -1 when it cannot be waited for.
int WaitExit(pid_t pid);

/// Spawn, then WaitExit: the program's exit status. Throws as Spawn.
int RunProgram(const std::vector<std::string>& args, const SpawnOptions& options = {});

}  // namespace ddp::twin::render
