#pragma once

/// @file
/// Writes a run's record as it goes (`twin run --record FILE`; the format is
/// twin/record/record_format.h). The record is the one output that is not all or nothing
/// (twin/io/output_files.h): what a run that crashes or is killed leaves is the point of it,
/// so it is written in place, each line by one write(2) of the whole line, newline included,
/// as soon as it happens. A killed run leaves every line before its last whole and at most a
/// cut last line, which the reader reports and drops. The file is created new (O_EXCL): an
/// earlier record is never overwritten. A run that never got to its first tick (a link that
/// does not answer, bad input found late) leaves no record: the writer removes a record with
/// no input line when it is destroyed without End.
///
/// A write that fails mid-run (a full disk) does not stop the car: the writer stops writing
/// and keeps the reason (error()), which `twin run` reports after the run (exit 1).

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "twin/episode/episode.h"
#include "twin/episode/run_metrics.h"
#include "twin/record/record_format.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {

/// The header of a `twin run` record: the scenario file's and car.yaml's text as they are
/// now (InputError naming a file that cannot be read), `scenario`'s truths and agents, the
/// run's options (`firmware`: --vesc-firmware as given; `margin`: --margin, if given).
RecordHeader RecordHeaderFor(const std::filesystem::path& scenario_file, const Scenario& scenario,
                             const EpisodeOptions& options, std::optional<double> margin,
                             const std::string& firmware, const std::filesystem::path& models_dir);

/// Writes one record; not copyable.
class RecordWriter final {
 public:
  /// Creates `path` (OutputPathError "--record PATH: ..." when it exists or cannot be
  /// created) and writes the header line.
  RecordWriter(std::filesystem::path path, const RecordHeader& header);
  ~RecordWriter();
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;

  /// Adds the record's hooks to `episode` (after any already set): the frames (on_frame),
  /// every TickInput (on_input), command (on_stack) and plan (on_plan), and the truth poses
  /// at t = 0 (the first on_step) and after every tick (on_tick), which a replay draws.
  void Attach(EpisodeOptions* episode);

  /// The last line: the run finished at `metrics.sim_time_s`, and why it ended early if it
  /// did (`link_lost`).
  void End(const RunMetrics& metrics);

  /// Why a write failed (the record then holds the lines before it); nothing while all did.
  const std::optional<std::string>& error() const { return error_; }
  /// Lines written so far.
  std::int64_t lines() const { return lines_; }

 private:
  // text that is not UTF-8 (none the twin makes) is replaced, not thrown mid-run
  void Write(const nlohmann::json& line) {
    WriteText(line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
  }
  void WriteText(const std::string& line);
  // closes and removes the file (a header that could not be written)
  void Discard();
  void WriteTruth(const World& world, double t);

  std::filesystem::path path_;
  int fd_ = -1;
  std::int64_t lines_ = 0;
  std::int64_t ticks_ = 0;  // input lines so far: the next command's tick is ticks_ - 1
  bool started_ = false;    // the first on_step came (the t = 0 truth is written)
  bool ended_ = false;
  std::optional<std::string> error_;
};

}  // namespace ddp::twin
