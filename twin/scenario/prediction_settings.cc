#include "twin/scenario/prediction_settings.h"

#include <cstdint>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <utility>

namespace ddp::twin {
namespace {

using Entry = std::pair<const char*, double*>;

// the given `key: number` entries of one sub-block into their fields (its keys checked by
// the caller, which lists them as CheckOnlyKeys needs)
void ReadNumbers(const Field& block, std::initializer_list<Entry> entries) {
  for (const Entry& e : entries) {
    if (auto v = block.Find(e.first)) *e.second = v->Number();
  }
}

}  // namespace

planner::PredictionParams ParsePrediction(const std::optional<Field>& block) {
  planner::PredictionParams p;
  if (!block) return p;
  if (!block->IsMap()) block->Fail("expected a mapping of model_error, tracker, rate, band, gate");
  block->CheckOnlyKeys(
      {"model_error", "separation_sigmas", "reaction_time", "tracker", "rate", "band", "gate"});
  if (auto v = block->Find("model_error")) p.model_error = v->Number();
  if (auto v = block->Find("separation_sigmas")) p.separation_sigmas = v->Number();
  if (auto v = block->Find("reaction_time")) p.reaction_time = v->Number();
  if (auto t = block->Find("tracker")) {
    t->CheckOnlyKeys({"acceleration_noise", "position_floor", "initial_speed_sigma"});
    ReadNumbers(*t, {{"acceleration_noise", &p.tracker.acceleration_noise},
                     {"position_floor", &p.tracker.position_floor},
                     {"initial_speed_sigma", &p.tracker.initial_speed_sigma}});
  }
  if (auto r = block->Find("rate")) {
    r->CheckOnlyKeys({"initial_sigma", "noise", "speed_error", "min_speed", "max", "phase_sigmas"});
    ReadNumbers(*r, {{"initial_sigma", &p.rate.initial_sigma},
                     {"noise", &p.rate.noise},
                     {"speed_error", &p.rate.speed_error},
                     {"min_speed", &p.rate.min_speed},
                     {"max", &p.rate.max},
                     {"phase_sigmas", &p.rate.phase_sigmas}});
  }
  if (auto b = block->Find("band")) {
    b->CheckOnlyKeys({"sigmas", "rate_error", "catch_all_accel"});
    ReadNumbers(*b, {{"sigmas", &p.band.sigmas},
                     {"rate_error", &p.band.rate_error},
                     {"catch_all_accel", &p.band.catch_all_accel}});
  }
  if (auto g = block->Find("gate")) {
    g->CheckOnlyKeys({"enter", "exit", "cycles", "lateral_error", "speed_error", "heading_error"});
    ReadNumbers(*g, {{"enter", &p.gate.enter},
                     {"exit", &p.gate.exit},
                     {"lateral_error", &p.gate.lateral_error},
                     {"speed_error", &p.gate.speed_error},
                     {"heading_error", &p.gate.heading_error}});
    if (auto c = g->Find("cycles")) {
      const std::int64_t n = c->Integer();
      if (n < 1 || n > 100) c->Fail("must be a whole number in 1..100");
      p.gate.cycles = static_cast<int>(n);
    }
  }
  try {
    planner::Validate(p);  // one check, the planner's: ranges and relations (exit <= enter)
  } catch (const std::invalid_argument& e) {
    std::string what = e.what();
    const std::string prefix = "prediction ";
    if (what.rfind(prefix, 0) == 0) what = what.substr(prefix.size());
    block->Fail(what);
  }
  return p;
}

}  // namespace ddp::twin
