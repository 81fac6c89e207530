#pragma once

/// @file
/// Input files (a problem JSON for `plan`, a scenario or car YAML for `twin`) must be regular
/// files: opening a FIFO blocks until someone writes to it (a hang, not an error), a directory
/// reads as nothing and a device as whatever it produces. Both binaries check with stat(2)
/// before they open a file, and refuse anything else as bad input (exit 2) naming the file.

#include <string>

namespace ddp::planner {

/// Throws InputError "PATH: not a regular file (a directory)" (or "a FIFO", "a device", ...)
/// unless `path`, symbolic links followed, is a regular file. A path that cannot be stat'ed
/// (missing, no permission) passes: the caller's open fails and says so. Only a check.
void RequireRegularFile(const std::string& path);

}  // namespace ddp::planner
