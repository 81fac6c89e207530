#pragma once

/// @file
/// The perturbations of `twin report` beyond the paper (its robustness section): what each
/// does to a run, how runs.json spells its kind, and how report.md describes it.

#include <optional>
#include <string>
#include <string_view>

namespace ddp::twin {

/// none: the scenario as written; noise: observation noise × level (a scenario without noise
/// scales the reference 0.02 m / 0.02 rad); shift: the truth level s later (< 0 sooner);
/// speed: the truth's script × level as fast; latency: the emulated VESC's actuation
/// latency, level s.
enum class PerturbationKind { kNone, kNoise, kShift, kSpeed, kLatency };

/// "none", "noise", "shift", "speed", "latency" (runs.json's report.perturbation).
const char* ToString(PerturbationKind kind);

/// The kind ToString names so, or nothing.
std::optional<PerturbationKind> PerturbationKindFromString(std::string_view name);

/// A kind at a level (× noise, s, × speed, s; 0 for none).
struct Perturbation {
  PerturbationKind kind = PerturbationKind::kNone;
  double level = 0.0;
  bool operator==(const Perturbation&) const = default;
};

/// "none (the scenarios as written)", "observation noise × 2", "truth 0.5 s later", "truth
/// 25 % faster", "actuation latency 0.05 s".
std::string DescribePerturbation(const Perturbation& p);

}  // namespace ddp::twin
