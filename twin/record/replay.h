#pragma once

/// @file
/// Replays a record (`twin replay`, README "Record and replay"): rebuilds the stack the run
/// had from the record's header (its scenario and car.yaml text, margin, planner, QP backend
/// and rates, through MakeStackConfig, the episode's own), feeds it the recorded TickInputs
/// one tick at a time, in lock-step, and compares each DriveCommand with the recorded one, bit
/// for bit. The stack reads nothing but its inputs, so the same inputs must give the same
/// commands; a difference is a changed stack or a changed record. With another planner the
/// differences are what the other planner would have done from the same inputs (its commands
/// would have moved the car elsewhere, which the recorded inputs cannot show).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "planner/core/planning_problem.h"
#include "planner/stack/autonomy_stack.h"
#include "twin/record/record_reader.h"
#include "twin/scenario/scenario.h"

namespace ddp::twin {

/// The first difference between a recorded and a replayed command.
struct ReplayDifference {
  std::int64_t tick = 0;
  std::int64_t line = 0;  ///< the recorded command's line
  double t = 0.0;
  std::string field;  ///< "speed" or "steering"
  double recorded = 0.0;
  double replayed = 0.0;
};

/// What a replay found.
struct ReplayResult {
  std::int64_t ticks = 0;      ///< ticks replayed with a recorded command to compare
  std::int64_t differing = 0;  ///< of them, those whose command differs
  std::optional<ReplayDifference> first;
  double max_speed_diff = 0.0;     ///< largest |replayed − recorded| speed (m/s)
  double max_steering_diff = 0.0;  ///< largest |replayed − recorded| steering (rad)
  double last_t = 0.0;             ///< time of the last tick replayed
};

/// The scenario of the record's run: its recorded text (scenes from models_dir), with the
/// run's margin and truths. InputError naming the record for a header that does not read.
Scenario RecordedScenario(const RecordHeader& header, const std::filesystem::path& models_dir);

/// The stack the record's run had, or with `planner` instead of its own.
planner::StackConfig RecordedStackConfig(const RecordHeader& header,
                                         const std::filesystem::path& models_dir,
                                         std::optional<planner::PlannerKind> planner = {});

/// Replays every tick of `record` up to its end (the last tick with its command).
/// `on_tick`, when set, is called after every replayed tick with the stack and the tick.
ReplayResult Replay(
    const Record& record, const std::filesystem::path& models_dir,
    std::optional<planner::PlannerKind> planner = {},
    const std::function<void(const planner::AutonomyStack&, const RecordTick&)>& on_tick = {});

}  // namespace ddp::twin
