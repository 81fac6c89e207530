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

// `path` absolute, its symbolic links resolved, also a final link whose target does not exist
// yet (weakly_canonical stops there): so a link to another output's (future) file is that file
// (40: the kernel's ELOOP bound).
fs::path Resolve(const fs::path& path, std::error_code& ec) {
  fs::path resolved = fs::weakly_canonical(fs::absolute(path, ec), ec);
  for (int hops = 0; !ec && hops < 40; ++hops) {
    std::error_code missing;  // a path that does not exist is no link: not an error
    if (!fs::is_symlink(fs::symlink_status(resolved, missing))) break;
    const fs::path target = fs::read_symlink(resolved, ec);
    if (!ec) resolved = fs::weakly_canonical(resolved.parent_path() / target, ec);
  }
  return resolved;
}

// Whether `path` lies inside the directory `dir` (both resolved), `dir` itself excluded.
bool Inside(const fs::path& path, const fs::path& dir) {
  auto p = path.begin();
  for (auto d = dir.begin(); d != dir.end(); ++d, ++p) {
    if (d->empty()) continue;  // the trailing "" of "a/b/"
    if (p == path.end() || *p != *d) return false;
  }
  return p != path.end();
}

// Two existing paths that are one file (hard links too), or two spellings of one path.
bool SameFile(const fs::path& a, const fs::path& b) {
  if (a == b) return true;
  std::error_code ec;
  return fs::equivalent(a, b, ec) && !ec;
}

// A unique hidden name beside `target`: ".NAME.<tag>-XXXXXX", created as an empty file or
// directory (so no one else takes it); empty when the folder refuses.
fs::path HiddenBeside(const fs::path& target, const char* tag, bool directory) {
  std::string pattern =
      (target.parent_path() / ("." + target.filename().string() + "." + tag + "-XXXXXX")).string();
  if (directory) return ::mkdtemp(pattern.data()) ? fs::path(pattern) : fs::path();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) return {};
  ::close(fd);
  return pattern;
}

}  // namespace

OutputFiles::~OutputFiles() {
  if (!committed_) RemoveTemporaries();
}

void OutputFiles::Add(const std::string& option, const fs::path& path) {
  Register(option, path, Kind::kFile);
}

void OutputFiles::AddWrittenElsewhere(const std::string& option, const fs::path& path) {
  Register(option, path, Kind::kElsewhere);
}

void OutputFiles::AddDirectory(const std::string& option, const fs::path& path) {
  Register(option, path, Kind::kStaged);
}

void OutputFiles::Container(const std::string& option, const fs::path& path) {
  Register(option, path, Kind::kContainer);
}

void OutputFiles::AddInput(const std::string& what, const fs::path& path) {
  std::error_code ec;
  if (path.empty() || !fs::exists(path, ec)) return;  // its reader says it is missing
  Input in{what, path, Resolve(path, ec)};
  if (ec) return;
  for (const Output& out : outputs_) CheckAgainstInput(out, in);
  inputs_.push_back(std::move(in));
}

void OutputFiles::CheckAgainstInput(const Output& out, const Input& in) const {
  const std::string name = Named(out.option, out.path);
  if (SameFile(out.resolved, in.resolved)) {
    throw OutputPathError(name + ": is " + in.what + " " + in.path.string() +
                          " (an output never replaces an input)");
  }
  if (out.directory && Inside(in.resolved, out.resolved)) {
    throw OutputPathError(name + ": holds " + in.what + " " + in.path.string() +
                          " (an output folder never holds an input)");
  }
}

void OutputFiles::Reserve(const std::string& option, const fs::path& path, bool directory) {
  Register(option, path, directory ? Kind::kReservedDirectory : Kind::kReservedFile);
}

void OutputFiles::Register(const std::string& option, const fs::path& path, Kind kind) {
  Output out;
  out.option = option;
  out.path = path;
  out.directory =
      kind == Kind::kStaged || kind == Kind::kContainer || kind == Kind::kReservedDirectory;
  out.external = kind == Kind::kReservedFile || kind == Kind::kReservedDirectory;
  out.elsewhere = kind == Kind::kElsewhere;
  out.staged = kind == Kind::kStaged;
  out.container = kind == Kind::kContainer;
  const std::string name = Named(out.option, out.path);
  if (out.path.empty()) throw OutputPathError(out.option + ": no path given");
  if (!out.directory && !out.path.has_filename()) {
    throw OutputPathError(name + ": names a directory, not a file");
  }
  std::error_code ec;
  out.resolved = Resolve(out.path, ec);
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
  // a reserved directory is created with its parents by its writer; a file or a staged
  // directory needs its folder (its temporary lies beside it)
  const bool needs_folder = !out.directory || out.staged;
  if (needs_folder && !fs::is_directory(out.resolved.parent_path(), ec)) {
    throw OutputPathError(name + ": no directory " + out.path.parent_path().string());
  }
  for (const Output& other : outputs_) {
    if (out.container || other.container) continue;  // it holds outputs: inputs only
    if (other.resolved == out.resolved) {
      throw OutputPathError(name + ": the same " + (out.directory ? "path" : "file") + " as " +
                            other.option + " " + other.path.string());
    }
    // a file inside a folder another output writes would be written over, or write over
    if (other.directory && Inside(out.resolved, other.resolved)) {
      throw OutputPathError(name + ": inside the folder of " + other.option + " " +
                            other.path.string());
    }
    if (out.directory && Inside(other.resolved, out.resolved)) {
      throw OutputPathError(name + ": holds " + other.option + " " + other.path.string() +
                            " (an output inside another output's folder)");
    }
  }
  for (const Input& in : inputs_) CheckAgainstInput(out, in);
  outputs_.push_back(std::move(out));
}

void OutputFiles::Begin() {
  const mode_t fresh_mode = NewFileMode();
  for (Output& out : outputs_) {
    if (out.external || out.container || out.stream || !out.temporary.empty()) continue;
    if (out.staged) {
      out.staging = HiddenBeside(out.resolved, "tmp", true);
      std::error_code ec;
      if (!out.staging.empty()) fs::create_directory(out.staging / out.resolved.filename(), ec);
      if (out.staging.empty() || ec) {
        const std::string why = out.staging.empty() ? std::strerror(errno) : ec.message();
        RemoveTemporaries();
        throw OutputPathError(Named(out.option, out.path) + ": cannot create a folder in " +
                              out.resolved.parent_path().string() + ": " + why);
      }
      out.temporary = out.staging / out.resolved.filename();
      continue;
    }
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
  try {
    for (Output& out : outputs_) {
      if (out.stream || out.elsewhere || out.staged) PlaceOne(out);
    }
  } catch (const OutputWriteError& e) {
    const std::string lost = PutBack();
    RemoveTemporaries();
    throw OutputWriteError(std::string(e.what()) +
                           (lost.empty() ? "; every output is as it was" : lost));
  }
  // every output is in place: the replaced targets can go
  for (Output& out : outputs_) {
    std::error_code ec;
    if (!out.backup.empty()) fs::remove_all(out.backup, ec);
    if (!out.staging.empty()) fs::remove_all(out.staging, ec);
    out.backup.clear();
    out.staging.clear();
    out.temporary.clear();
  }
  committed_ = true;
}

void OutputFiles::PlaceOne(Output& out) {
  const std::string name = Named(out.option, out.path);
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(out.resolved, ec);
  if (fs::exists(st) && fs::is_directory(st) != out.staged) {
    // changed kind since Register (a file output's target became a folder): never replaced
    throw OutputWriteError(name + ": is no longer a " +
                           (out.staged ? "directory" : "regular file"));
  }
  if (fs::exists(st)) {
    // keep what it replaces: a hard link leaves the target in place until the rename
    out.backup = HiddenBeside(out.resolved, "bak", out.staged);
    if (out.backup.empty()) {
      throw OutputWriteError(name + ": cannot keep a backup of it: " + std::strerror(errno));
    }
    if (!out.staged) {
      ::unlink(out.backup.c_str());
      out.backup_linked = ::link(out.resolved.c_str(), out.backup.c_str()) == 0;
    }
    if (!out.backup_linked) {
      // a directory (onto the empty one HiddenBeside made), or no hard links on this file system
      fs::rename(out.resolved, out.backup, ec);
      if (ec) {
        const std::string why = ec.message();
        fs::remove(std::exchange(out.backup, {}), ec);
        throw OutputWriteError(name + ": cannot keep a backup of it: " + why);
      }
    }
  }
  fs::rename(out.temporary, out.resolved, ec);
  if (ec) {
    throw OutputWriteError(name + ": cannot rename " + out.temporary.string() +
                           " into place: " + ec.message());
  }
  out.placed = true;
}

std::string OutputFiles::PutBack() noexcept {
  std::string lost;
  for (Output& out : outputs_) {
    std::error_code ec;
    if (out.placed && out.backup.empty()) {
      fs::remove_all(out.resolved, ec);  // there was none
    } else if (out.placed || (!out.backup.empty() && !out.backup_linked)) {
      if (out.placed && out.staged) fs::remove_all(out.resolved, ec);
      fs::rename(out.backup, out.resolved, ec);  // over the new file: atomic
    } else if (!out.backup.empty()) {
      fs::remove(out.backup, ec);  // a link to the target, which never moved
    }
    if (ec) {
      lost += "; could not put back " + Named(out.option, out.path) +
              (out.backup.empty() ? "" : " (its previous content is " + out.backup.string() + ")");
    }
    if (!ec) out.backup.clear();
    out.placed = false;
    out.backup_linked = false;
  }
  return lost;
}

void OutputFiles::RemoveTemporaries() noexcept {
  for (Output& out : outputs_) {
    if (out.stream) out.stream.reset();  // closes it
    std::error_code ec;
    if (!out.staging.empty()) {
      fs::remove_all(out.staging, ec);  // the staged directory and all it holds
    } else if (!out.temporary.empty()) {
      fs::remove(out.temporary, ec);
    }
    out.staging.clear();
    out.temporary.clear();
  }
}

OutputFiles::Output& OutputFiles::Find(const std::string& option) {
  for (Output& out : outputs_) {
    if (out.option == option && !out.external && !out.container) return out;
  }
  throw std::logic_error("OutputFiles: no output " + option);
}

const OutputFiles::Output& OutputFiles::Find(const std::string& option) const {
  for (const Output& out : outputs_) {
    if (out.option == option && !out.external && !out.container) return out;
  }
  throw std::logic_error("OutputFiles: no output " + option);
}

}  // namespace ddp::twin
