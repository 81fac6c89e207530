#include "twin/io/output_files.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <system_error>
#include <utility>

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;

std::string Named(const std::string& option, const fs::path& path) {
  return option + " " + path.string();
}

// The permissions a new file gets from open(2) with 0666: what the user expects of an output
// (mkstemp's 0600 would hide it from the group).
mode_t NewFileMode() {
  const mode_t mask = ::umask(0);
  ::umask(mask);  // umask has no read-only form; the CLI is single-threaded here
  return 0666 & ~mask;
}

}  // namespace

OutputFiles::~OutputFiles() {
  if (!committed_) RemoveTemporaries();
}

void OutputFiles::Add(const std::string& option, const fs::path& path) {
  Output out;
  out.option = option;
  out.path = path;
  Register(std::move(out));
}

void OutputFiles::AddWrittenElsewhere(const std::string& option, const fs::path& path) {
  Output out;
  out.option = option;
  out.path = path;
  out.elsewhere = true;
  Register(std::move(out));
}

void OutputFiles::Reserve(const std::string& option, const fs::path& path, bool directory) {
  Output out;
  out.option = option;
  out.path = path;
  out.directory = directory;
  out.external = true;
  Register(std::move(out));
}

void OutputFiles::Register(Output out) {
  const std::string name = Named(out.option, out.path);
  if (out.path.empty()) throw OutputPathError(out.option + ": no path given");
  if (!out.directory && !out.path.has_filename()) {
    throw OutputPathError(name + ": names a directory, not a file");
  }
  std::error_code ec;
  out.resolved = fs::weakly_canonical(fs::absolute(out.path, ec), ec);
  // weakly_canonical stops at a link whose target does not exist yet: follow it by hand, so
  // a link to another output's (future) file is that file (40: the kernel's ELOOP bound)
  for (int hops = 0; !ec && hops < 40; ++hops) {
    std::error_code missing;  // a path that does not exist is no link: not an error
    if (!fs::is_symlink(fs::symlink_status(out.resolved, missing))) break;
    const fs::path target = fs::read_symlink(out.resolved, ec);
    if (!ec) out.resolved = fs::weakly_canonical(out.resolved.parent_path() / target, ec);
  }
  if (ec) throw OutputPathError(name + ": " + ec.message());
  const fs::file_status st = fs::status(out.resolved, ec);
  if (fs::exists(st)) {
    if (out.directory && !fs::is_directory(st)) {
      throw OutputPathError(name + ": exists and is not a directory");
    }
    if (!out.directory && fs::is_directory(st)) throw OutputPathError(name + ": is a directory");
    if (!out.directory && !fs::is_regular_file(st)) {
      // renaming over a device or a pipe would replace it, not write to it
      throw OutputPathError(name + ": exists and is not a regular file");
    }
  }
  // a directory output is created with its parents by its writer; a file needs its folder
  if (!out.directory && !fs::is_directory(out.resolved.parent_path(), ec)) {
    throw OutputPathError(name + ": no directory " + out.path.parent_path().string());
  }
  for (const Output& other : outputs_) {
    if (other.resolved == out.resolved) {
      throw OutputPathError(name + ": the same " + (out.directory ? "path" : "file") + " as " +
                            other.option + " " + other.path.string());
    }
  }
  outputs_.push_back(std::move(out));
}

void OutputFiles::Begin() {
  const mode_t fresh_mode = NewFileMode();
  for (Output& out : outputs_) {
    if (out.external || out.stream || !out.temporary.empty()) continue;
    // ".NAME.tmp-XXXXXX" beside the target: the same file system (rename is atomic), hidden,
    // and a name mkstemp guarantees did not exist
    std::string pattern =
        (out.resolved.parent_path() / ("." + out.resolved.filename().string() + ".tmp-XXXXXX"))
            .string();
    const int fd = ::mkstemp(pattern.data());
    if (fd < 0) {
      const std::string why = std::strerror(errno);
      RemoveTemporaries();
      throw OutputPathError(Named(out.option, out.path) + ": cannot create a file in " +
                            out.resolved.parent_path().string() + ": " + why);
    }
    out.temporary = pattern;
    struct stat target {};
    const mode_t mode =
        ::stat(out.resolved.c_str(), &target) == 0 ? (target.st_mode & 07777) : fresh_mode;
    (void)::fchmod(fd, mode);  // best effort: a file system without modes keeps its own
    ::close(fd);
    if (out.elsewhere) continue;  // its writer fills the temporary; it stays reserved, empty
    out.stream = std::make_unique<std::ofstream>(out.temporary, std::ios::binary | std::ios::trunc);
    if (!*out.stream) {
      RemoveTemporaries();
      throw OutputPathError(Named(out.option, out.path) + ": cannot write " +
                            out.temporary.string());
    }
  }
}

std::ostream& OutputFiles::Stream(const std::string& option) {
  Output& out = Find(option);
  if (out.elsewhere) {
    throw std::logic_error("OutputFiles::Stream(" + option + "): written elsewhere, no stream");
  }
  if (!out.stream) throw std::logic_error("OutputFiles::Stream(" + option + "): not begun");
  return *out.stream;
}

fs::path OutputFiles::TemporaryOf(const std::string& option) const {
  return Find(option).temporary;
}

void OutputFiles::Commit() {
  for (Output& out : outputs_) {
    if (out.elsewhere) {
      // its writer renames its finished file onto the temporary: still the empty file of
      // Begin (or gone, or a partial write that left nothing) means it did not finish
      std::error_code ec;
      const fs::file_status st = fs::symlink_status(out.temporary, ec);
      const bool written =
          !ec && fs::is_regular_file(st) && fs::file_size(out.temporary, ec) > 0 && !ec;
      if (!written) {
        RemoveTemporaries();
        throw OutputWriteError(Named(out.option, out.path) + ": " + out.temporary.string() +
                               " was not written; no output was written");
      }
      continue;
    }
    if (!out.stream) continue;
    out.stream->flush();
    out.stream->close();
    if (out.stream->fail()) {
      RemoveTemporaries();
      throw OutputWriteError(Named(out.option, out.path) + ": writing " + out.temporary.string() +
                             " failed; no output was written");
    }
  }
  for (Output& out : outputs_) {
    if (!out.stream && !out.elsewhere) continue;
    std::error_code ec;
    fs::rename(out.temporary, out.resolved, ec);
    if (ec) {
      RemoveTemporaries();
      throw OutputWriteError(Named(out.option, out.path) + ": cannot rename " +
                             out.temporary.string() + " into place: " + ec.message());
    }
    out.temporary.clear();
  }
  committed_ = true;
}

void OutputFiles::RemoveTemporaries() noexcept {
  for (Output& out : outputs_) {
    if (out.stream) out.stream.reset();  // closes it
    if (!out.temporary.empty()) {
      std::error_code ec;
      fs::remove(out.temporary, ec);
      out.temporary.clear();
    }
  }
}

OutputFiles::Output& OutputFiles::Find(const std::string& option) {
  for (Output& out : outputs_) {
    if (out.option == option && !out.external) return out;
  }
  throw std::logic_error("OutputFiles: no output " + option);
}

const OutputFiles::Output& OutputFiles::Find(const std::string& option) const {
  for (const Output& out : outputs_) {
    if (out.option == option && !out.external) return out;
  }
  throw std::logic_error("OutputFiles: no output " + option);
}

}  // namespace ddp::twin
