// The report's perturbations (twin/report/perturbation.h): runs.json's spelling of each kind
// reads back, and report.md's description of each.

#include "twin/report/perturbation.h"

#include <gtest/gtest.h>

namespace ddp::twin {
namespace {

TEST(Perturbation, KindsSpellAsRunsJsonDoesAndReadBack) {
  const std::pair<PerturbationKind, const char*> kinds[] = {
      {PerturbationKind::kNone, "none"},
      {PerturbationKind::kNoise, "noise"},
      {PerturbationKind::kShift, "shift"},
      {PerturbationKind::kSpeed, "speed"},
      {PerturbationKind::kLatency, "latency"}};
  for (const auto& [kind, name] : kinds) {
    EXPECT_STREQ(ToString(kind), name);
    EXPECT_EQ(PerturbationKindFromString(name), kind);
  }
  EXPECT_FALSE(PerturbationKindFromString("Noise"));
  EXPECT_FALSE(PerturbationKindFromString(""));
}

TEST(Perturbation, EqualWhenKindAndLevelAre) {
  EXPECT_EQ((Perturbation{PerturbationKind::kNoise, 3.0}),
            (Perturbation{PerturbationKind::kNoise, 3.0}));
  EXPECT_NE((Perturbation{PerturbationKind::kNoise, 3.0}),
            (Perturbation{PerturbationKind::kNoise, 2.0}));
  EXPECT_NE((Perturbation{PerturbationKind::kShift, 0.5}),
            (Perturbation{PerturbationKind::kSpeed, 0.5}));
  EXPECT_EQ(Perturbation{}, (Perturbation{PerturbationKind::kNone, 0.0}));
}

TEST(Perturbation, DescriptionsAsTheReportWritesThem) {
  EXPECT_EQ(DescribePerturbation({}), "none (the scenarios as written)");
  EXPECT_EQ(DescribePerturbation({PerturbationKind::kNoise, 3.0}), "observation noise × 3");
  EXPECT_EQ(DescribePerturbation({PerturbationKind::kNoise, 0.25}), "observation noise × 0.25");
  EXPECT_EQ(DescribePerturbation({PerturbationKind::kShift, 0.5}), "truth 0.5 s later");
  EXPECT_EQ(DescribePerturbation({PerturbationKind::kShift, -0.5}), "truth 0.5 s sooner");
  EXPECT_EQ(DescribePerturbation({PerturbationKind::kShift, 0.0}), "truth 0 s later");
  EXPECT_EQ(DescribePerturbation({PerturbationKind::kSpeed, 1.3}), "truth 30 % faster");
  EXPECT_EQ(DescribePerturbation({PerturbationKind::kSpeed, 0.7}), "truth 30 % slower");
  EXPECT_EQ(DescribePerturbation({PerturbationKind::kSpeed, 1.0}), "truth 0 % faster");
  EXPECT_EQ(DescribePerturbation({PerturbationKind::kLatency, 0.1}), "actuation latency 0.1 s");
}

}  // namespace
}  // namespace ddp::twin
