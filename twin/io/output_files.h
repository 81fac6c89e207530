#pragma once

/// @file
/// The files a command writes, all or nothing (`twin run --json/--log/--clip/--sheet`, `twin
/// sweep --json`). Every path is checked before the run starts: not a directory or other
/// non-regular file, in an existing folder, and no two outputs (nor the directories other code
/// writes: --frames, --media) on one file. Begin() then creates each output's temporary file
/// with a unique name beside its target (mkstemp: ".NAME.tmp-XXXXXX", so a user's NAME.tmp is
/// never touched) — a folder that cannot be written fails there, still before the run — and
/// Commit() renames them into place only once every one of them has been written completely.
/// Anything else (an exception, a failed write) removes the temporaries and leaves every
/// target as it was. Files written by other code (the clip's MP4, its sheet PNG) take part
/// through AddWrittenElsewhere: that code writes the temporary, Commit renames it with the
/// rest. Directories (--frames, --media) are only checked up front (Reserve): their files are
/// written one by one as the run goes, and a failed run may leave some of them.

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

  /// Flushes and closes every temporary; if all were written completely, renames each onto
  /// its target, else removes them all and throws OutputWriteError naming the first that
  /// failed. (Renames within one folder do not fail once the file is written, so the targets
  /// change together.)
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
    std::filesystem::path temporary;
    std::unique_ptr<std::ofstream> stream;
  };
  void Register(Output out);
  Output& Find(const std::string& option);
  const Output& Find(const std::string& option) const;
  void RemoveTemporaries() noexcept;

  std::vector<Output> outputs_;
  bool committed_ = false;
};

}  // namespace ddp::twin
