#include "planner/core/plan.h"

#include <gtest/gtest.h>

namespace ddp::planner {
namespace {

TEST(BranchToFollow, TheFirstMostProbable) {
  Plan plan;
  plan.branches.resize(3);
  plan.branches[0].probability = 0.3;
  plan.branches[1].probability = 0.35;
  plan.branches[2].probability = 0.35;
  EXPECT_EQ(BranchToFollow(plan), 1);
}

}  // namespace
}  // namespace ddp::planner
