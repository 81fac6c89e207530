#pragma once

/// @file
/// Reads a record (twin/record/record_format.h) back: its header, every tick's input and
/// command, and the truth poses a replay draws. A record is append-only and written a whole
/// line at a time, so a run that was killed leaves at most its last line cut: a last line
/// without its newline is dropped and reported (Record::cut_bytes), never an error. Any other
/// line that does not read — not JSON, not an object, a field missing or of the wrong type,
/// ticks out of order, a line after "end" — is an InputError naming the file, the line
/// number and the field. Lines of kinds this reader does not know are skipped (a later writer
/// may add kinds; a new meaning of a known one would be a new version).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "bridge/core/drive_command.h"
#include "planner/geometry/pose2.h"
#include "planner/stack/autonomy_stack.h"
#include "twin/record/record_format.h"

namespace ddp::twin {

/// One tick of the record: the input the stack got and the command it sent.
struct RecordTick {
  std::int64_t line = 0;  ///< the input's line number (1-based)
  planner::TickInput input;
  std::optional<bridge::DriveCommand> command;  ///< none: the record ends before it
  std::int64_t command_line = 0;
};

/// Where the world had the ego and the agents at `t` (a twin run: the physics' truth; a real
/// car: the stack's estimate as mirrored into the world, and the virtual agents).
struct RecordTruth {
  double t = 0.0;
  planner::Pose2 ego;
  double ego_speed = 0.0;
  double ego_steering = 0.0;
  std::vector<planner::Pose2> agents;
};

/// A record as read.
struct Record {
  RecordHeader header;
  std::vector<RecordTick> ticks;
  std::vector<RecordTruth> truth;
  std::int64_t frames_out = 0, frames_in = 0, plans = 0;
  std::int64_t lines = 0;      ///< whole lines read
  bool ended = false;          ///< the "end" line is there: the run finished
  std::int64_t cut_bytes = 0;  ///< bytes of a cut last line dropped (0: none)
};

/// The record at `file`; InputError "FILE: ..." when it cannot be read.
Record ReadRecord(const std::filesystem::path& file);
/// The record in `text`; `label` names it in errors ("FILE: line N: field: problem").
Record ParseRecord(const std::string& text, const std::string& label);

}  // namespace ddp::twin
