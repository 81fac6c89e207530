#pragma once

/// @file
/// The files a command writes, all or nothing (`twin run --json/--log/--clip/--sheet`, `twin
/// sweep --json`, `twin report`'s report.md, runs.json and plots/). Every path is checked
/// before the run starts: not a directory or other non-regular file, in an existing folder, no
/// two outputs (nor the directories other code writes: --frames, --media) on one file, no
/// output inside another output's directory, and no output on an input (AddInput: the
/// scenario, the car file; compared by file identity, symbolic links followed) nor a directory
/// output holding one. Begin() then creates each output's temporary with a unique name beside
/// its target (mkstemp: ".NAME.tmp-XXXXXX", so a user's NAME.tmp is never touched) — a folder
/// that cannot be written fails there, still before the run — and Commit() puts them in place
/// only once every one of them has been written completely.
///
/// Commit's order and guarantee: for each output in the order added, the target it replaces
/// (if any) is first kept as a hidden backup ".NAME.bak-XXXXXX" beside it (a hard link, so the
/// target never goes missing; a directory, or a file system without links, is renamed), then
/// the temporary is renamed onto the target. If any of these steps fails, every output already
/// put in place is put back (its backup renamed over it, or the new file removed where there
/// was none) before Commit throws: each target is as it was. Only once every rename succeeded
/// are the backups removed. (A crash between the two leaves a backup file, never a mix
/// without one.) Anything else (an exception, a failed write, a stop signal unwinding the
/// command) removes the temporaries and leaves every target as it was. Files written by
/// other code (the clip's MP4, its sheet PNG) take part through AddWrittenElsewhere, a
/// directory (report's plots/) through AddDirectory. Directories reserved with Reserve
/// (--frames, --media) are only checked up front: their files are written one by one as the
/// run goes.

#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "twin/io/input_error.h"

namespace ddp::twin {

/// An output path that cannot be used: the message names the option and the path. A usage
/// error, found before the run (exit status 2).
class OutputPathError : public InputError {
 public:
  using InputError::InputError;
};

/// Writing the outputs failed after the run (a full disk, ...): the message names the option
/// and the file. Nothing was renamed into place.
class OutputWriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The output files of one command. Not copyable; the destructor removes the temporaries of
/// a set that was not committed.
class OutputFiles final {
 public:
  OutputFiles() = default;
  ~OutputFiles();
  OutputFiles(const OutputFiles&) = delete;
  OutputFiles& operator=(const OutputFiles&) = delete;

  /// Registers the file `option` (e.g. "--json") writes at `path`. Throws OutputPathError if
  /// the path is empty, an existing directory or other non-regular file, its folder does not
  /// exist, or it is the same file (symbolic links followed) as an output already registered.
  void Add(const std::string& option, const std::filesystem::path& path);

  /// Registers a file that other code writes (the clip's MP4, its sheet PNG), with the checks
  /// of Add. Begin creates its temporary (empty, so the name is reserved); that code writes
  /// TemporaryOf(option) instead of `path` (it may write its own file beside it and rename it
  /// onto the temporary). Commit renames it into place with the others, and fails — renaming
  /// nothing — if it is missing, not a regular file or empty (not written completely).
  void AddWrittenElsewhere(const std::string& option, const std::filesystem::path& path);

  /// Registers a directory that other code fills (report's plots/): Begin creates the staging
  /// folder ".NAME.tmp-XXXXXX/" beside it, and TemporaryOf(option) is "<staging>/NAME", a
  /// directory of the target's own name (a script run inside it sees the name it will have).
  /// Commit renames it onto the target; an existing target directory is replaced whole (it is
  /// the backup until every rename succeeded). Checks as Add, with a directory for a file.
  void AddDirectory(const std::string& option, const std::filesystem::path& path);

  /// Registers a file or directory the command reads (`what`: "the scenario", "the car
  /// file"): Throws OutputPathError naming the output's option and the input when an output
  /// (registered before or after) is the same file, symbolic links followed, or a directory
  /// output (AddDirectory, Reserve, Container) holds it. A path that does not exist is ignored
  /// (its reader reports it).
  void AddInput(const std::string& what, const std::filesystem::path& path);

  /// Registers the folder the command's own outputs lie in (report's --out), only so that no
  /// input lies inside it (AddInput): outputs may. It need not exist yet.
  void Container(const std::string& option, const std::filesystem::path& path);

  /// Registers a path written by other code outside the commit (--frames or --media: a
  /// directory, which may not exist yet; its files appear as the run goes), only for the
  /// checks of Add: its kind, its folder, and no other output on it.
  void Reserve(const std::string& option, const std::filesystem::path& path, bool directory);

  /// Creates the temporary file of every output added (unique names beside the targets, the
  /// targets' permissions or the umask's). Throws OutputPathError naming the option if one
  /// cannot be created; then none is left.
  void Begin();

  /// The stream of the output of `option` (after Begin). std::logic_error for an option not
  /// added (or added by AddWrittenElsewhere: it has no stream).
  std::ostream& Stream(const std::string& option);

  /// Flushes and closes every temporary; if all were written completely, puts each in place
  /// in the order of the file comment (backup, rename; backups removed at the end), else
  /// removes them all. Throws OutputWriteError naming the first output that failed; then every
  /// target is as it was (the message says which one could not be put back, if any).
  void Commit();

  /// The temporary file of `option` (after Begin): the path an AddWrittenElsewhere output's
  /// writer is given; for the others, for tests.
  std::filesystem::path TemporaryOf(const std::string& option) const;

 private:
  struct Output {
    std::string option;
    std::filesystem::path path;      // as given, for messages
    std::filesystem::path resolved;  // absolute, symbolic links resolved: the file written
    bool directory = false;
    bool external = false;   // a directory written by other code: checked only (Reserve)
    bool elsewhere = false;  // a file other code writes into `temporary` (AddWrittenElsewhere)
    bool staged = false;     // a directory filled in `temporary` (AddDirectory)
    bool container = false;  // holds outputs, checked against inputs only (Container)
    std::filesystem::path temporary;  // staged: <staging>/NAME
    std::filesystem::path staging;    // staged: the ".NAME.tmp-XXXXXX" folder around it
    std::filesystem::path backup;     // during Commit: the replaced target, kept until the end
    bool backup_linked = false;       // the backup is a hard link: the target never moved
    bool placed = false;              // during Commit: renamed onto the target
    std::unique_ptr<std::ofstream> stream;
  };
  struct Input {
    std::string what;
    std::filesystem::path path;
    std::filesystem::path resolved;
  };
  // What a registration is: the public Add*, Container and Reserve, one each.
  enum class Kind { kFile, kElsewhere, kStaged, kContainer, kReservedFile, kReservedDirectory };
  void Register(const std::string& option, const std::filesystem::path& path, Kind kind);
  void CheckAgainstInput(const Output& out, const Input& in) const;
  void PlaceOne(Output& out);
  std::string PutBack() noexcept;
  Output& Find(const std::string& option);
  const Output& Find(const std::string& option) const;
  void RemoveTemporaries() noexcept;

  std::vector<Output> outputs_;
  std::vector<Input> inputs_;
  bool committed_ = false;
};

}  // namespace ddp::twin
