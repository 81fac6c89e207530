// The planner names (planner/core/planning_problem.h): kAllPlanners lists each kind once, in
// the order the sweep and the report use, and every name reads back as its kind.

#include "planner/core/planning_problem.h"

#include <gtest/gtest.h>

#include <set>
#include <string>

namespace ddp::planner {
namespace {

TEST(PlanningProblem, AllPlannersInTheReportsOrder) {
  ASSERT_EQ(kAllPlanners.size(), 3U);
  EXPECT_STREQ(ToString(kAllPlanners[0]), "multi");
  EXPECT_STREQ(ToString(kAllPlanners[1]), "most_likely");
  EXPECT_STREQ(ToString(kAllPlanners[2]), "conservative");
}

TEST(PlanningProblem, EveryPlannerNameReadsBack) {
  std::set<std::string> names;
  for (const PlannerKind k : kAllPlanners) {
    names.insert(ToString(k));
    EXPECT_EQ(PlannerKindFromString(ToString(k)), k);
    // the message's list names it
    EXPECT_NE(std::string(kPlannerKindChoices).find(ToString(k)), std::string::npos);
  }
  EXPECT_EQ(names.size(), kAllPlanners.size());
  EXPECT_FALSE(PlannerKindFromString("Multi"));
  EXPECT_FALSE(PlannerKindFromString(""));
  EXPECT_FALSE(PlannerKindFromString("unknown"));
}

}  // namespace
}  // namespace ddp::planner
