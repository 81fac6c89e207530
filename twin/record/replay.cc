#include "twin/record/replay.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

#include "twin/car/car_config.h"
#include "twin/episode/episode.h"
#include "twin/episode/stack_setup.h"
#include "twin/io/input_error.h"

namespace ddp::twin {

namespace {

// bit for bit: a replay claims the same bits, so -0 is not 0 and NaN equals NaN
bool Same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace

Scenario RecordedScenario(const RecordHeader& h, const std::filesystem::path& models_dir) {
  Scenario sc = ParseScenario(h.scenario_text, h.scenario_file + " (as recorded)", models_dir);
  if (h.margin) {
    if (!(std::isfinite(*h.margin) && *h.margin >= 0.0)) {
      throw InputError(h.scenario_file + " (record header): margin: must be a number ≥ 0");
    }
    OverrideMargins(sc, *h.margin);
  }
  for (const auto& [agent, future] : h.truths) OverrideTruth(sc, agent, future);
  return sc;
}

planner::StackConfig RecordedStackConfig(const RecordHeader& h,
                                         const std::filesystem::path& models_dir,
                                         std::optional<planner::PlannerKind> planner) {
  const Scenario sc = RecordedScenario(h, models_dir);
  const CarConfig car = ParseCarConfig(h.car_text, "car.yaml (as recorded)");
  EpisodeOptions opt;
  const std::optional<planner::PlannerKind> recorded = planner::PlannerKindFromString(h.planner);
  if (!recorded) {
    throw InputError("record header: planner: " + h.planner + ": must be " +
                     planner::kPlannerKindChoices);
  }
  opt.planner = planner.value_or(*recorded);
  opt.solver = h.solver;
  opt.rates = h.rates;
  return MakeStackConfig(sc, car, opt);
}

ReplayResult Replay(
    const Record& record, const std::filesystem::path& models_dir,
    std::optional<planner::PlannerKind> planner,
    const std::function<void(const planner::AutonomyStack&, const RecordTick&)>& on_tick) {
  planner::AutonomyStack stack(RecordedStackConfig(record.header, models_dir, planner));
  ReplayResult r;
  for (const RecordTick& tick : record.ticks) {
    if (!tick.command) break;  // a cut record: its last input never got its command
    const bridge::DriveCommand replayed = stack.Tick(tick.input);
    if (on_tick) on_tick(stack, tick);
    const bridge::DriveCommand& recorded = *tick.command;
    const bool speed_same = Same(replayed.speed, recorded.speed);
    const bool steering_same = Same(replayed.steering, recorded.steering);
    if (!speed_same || !steering_same) {
      ++r.differing;
      if (!r.first) {
        r.first = speed_same ? ReplayDifference{r.ticks,    tick.command_line, tick.input.now,
                                                "steering", recorded.steering, replayed.steering}
                             : ReplayDifference{r.ticks, tick.command_line, tick.input.now,
                                                "speed", recorded.speed,    replayed.speed};
      }
      r.max_speed_diff = std::max(r.max_speed_diff, std::abs(replayed.speed - recorded.speed));
      r.max_steering_diff =
          std::max(r.max_steering_diff, std::abs(replayed.steering - recorded.steering));
    }
    r.last_t = tick.input.now;
    ++r.ticks;
  }
  return r;
}

}  // namespace ddp::twin
