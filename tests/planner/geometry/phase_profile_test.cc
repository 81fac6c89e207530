#include "planner/geometry/phase_profile.h"

#include <gtest/gtest.h>

#include <cmath>

namespace ddp::planner {
namespace {

// 1 m/s for 2 s, a 3 s pause at arc 2, then 1 m/s to the route's end at arc 6 (t = 9)
AgentMotion Pausing() {
  return AgentMotion(Path({{0, 0}, {6, 0}}),
                     SpeedProfile::Piecewise({{0, 1}, {2, 1}, {2.001, 0}, {5, 0}, {5.001, 1}}));
}

TEST(PhaseProfileTest, AMovingPointIsOnePhaseAndAPauseIsItsWholeDuration) {
  const PhaseProfile p(Pausing());
  const PhaseInterval moving = p.PhaseRange(1.0);
  EXPECT_NEAR(moving.lo, 1.0, 1e-8);
  EXPECT_NEAR(moving.hi, 1.0, 1e-8);
  const double pause_arc = p.ArcAt(3.0);
  const PhaseInterval pause = p.PhaseRange(pause_arc);
  EXPECT_NEAR(pause.lo, 2.001, 1e-3);
  EXPECT_NEAR(pause.hi, 5.0, 1e-3);
  EXPECT_NEAR(p.ArcAt(p.PhaseRange(4.0).lo), 4.0, 1e-8);
}

TEST(PhaseProfileTest, TheEndsOfTheScript) {
  const PhaseProfile p(Pausing());
  EXPECT_NEAR(p.final_arc(), 6.0, 1e-12);
  EXPECT_NEAR(p.final_phase(), 9.0005, 1e-3);
  const PhaseInterval beyond = p.PhaseRange(7.0);
  EXPECT_EQ(beyond.lo, p.final_phase());
  EXPECT_TRUE(std::isinf(beyond.hi));
  EXPECT_EQ(p.PhaseRange(-1.0).lo, 0.0);
  // a script that waits 2 s at its start: at arc 0 it is anywhere in [0, 2]
  const PhaseProfile waits(
      AgentMotion(Path({{0, 0}, {5, 0}}), SpeedProfile::Piecewise({{0, 0}, {2, 0}, {2.001, 1}})));
  EXPECT_NEAR(waits.PhaseRange(0.0).hi, 2.0, 1e-3);
  // standing still forever: every phase
  const PhaseProfile still(AgentMotion(Path({{0, 0}, {1, 0}}), SpeedProfile::Constant(0.0)));
  EXPECT_TRUE(std::isinf(still.PhaseRange(0.0).hi));
}

}  // namespace
}  // namespace ddp::planner
