#include "twin/report/perturbation.h"

#include <array>
#include <cmath>

#include "twin/io/number_format.h"

namespace ddp::twin {

namespace {

constexpr std::array<PerturbationKind, 5> kKinds = {
    PerturbationKind::kNone, PerturbationKind::kNoise, PerturbationKind::kShift,
    PerturbationKind::kSpeed, PerturbationKind::kLatency};

}  // namespace

const char* ToString(PerturbationKind kind) {
  switch (kind) {
    case PerturbationKind::kNone:
      return "none";
    case PerturbationKind::kNoise:
      return "noise";
    case PerturbationKind::kShift:
      return "shift";
    case PerturbationKind::kSpeed:
      return "speed";
    case PerturbationKind::kLatency:
      return "latency";
  }
  return "unknown";
}

std::optional<PerturbationKind> PerturbationKindFromString(std::string_view name) {
  for (const PerturbationKind kind : kKinds) {
    if (name == ToString(kind)) return kind;
  }
  return std::nullopt;
}

std::string DescribePerturbation(const Perturbation& p) {
  const double level = p.level;
  switch (p.kind) {
    case PerturbationKind::kNone:
      return "none (the scenarios as written)";
    case PerturbationKind::kNoise:
      return "observation noise × " + FormatGeneral(level);
    case PerturbationKind::kShift:
      return "truth " + FormatGeneral(std::abs(level)) + " s " + (level >= 0 ? "later" : "sooner");
    case PerturbationKind::kSpeed: {
      const double pct = std::round(100.0 * (level - 1.0));
      return "truth " + FormatGeneral(std::abs(pct)) + " % " + (level >= 1.0 ? "faster" : "slower");
    }
    case PerturbationKind::kLatency:
      return "actuation latency " + FormatGeneral(level) + " s";
  }
  return std::string(ToString(p.kind)) + " " + FormatGeneral(level);
}

}  // namespace ddp::twin
