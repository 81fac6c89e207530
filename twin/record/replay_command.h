#pragma once

/// @file
/// `twin replay RECORD [--planner P] [--clip F.mp4|--sheet F.png|--frames DIR ...]` (README
/// "Record and replay"): reads the record, replays it (twin/record/replay.h), prints what it
/// found and, with a clip option, draws the recorded run: the ego and the agents where the
/// record's truth lines have them, the overlays from the replayed stack.

#include <ostream>
#include <string>

#include "twin/clip/clip_session.h"

namespace ddp::twin {

/// `twin replay`'s options as typed; validated by RunReplay.
struct ReplayRequest {
  std::string record;   ///< the record file
  std::string planner;  ///< empty: the record's own
  ClipRequest clip;
};

/// Runs `twin replay`. Returns 0 when every command is the same as recorded (or, with another
/// planner than the record's, after printing how its commands differ), 1 naming the first
/// tick that differs; throws InputError for a bad record or option (exit 2), and what the
/// clip's writing throws.
int RunReplay(const ReplayRequest& request, std::ostream& out, std::ostream& err);

}  // namespace ddp::twin
