// How a truth prints (twin/scenario/truth_text.h): the one spelling the summary, the sweep
// table, the clips' overlay and the report share.

#include "twin/scenario/truth_text.h"

#include <gtest/gtest.h>

namespace ddp::twin {
namespace {

TEST(TruthText, AgentsInNameOrderJoinedByCommas) {
  EXPECT_EQ(TruthText({{"ped", "crosses"}}), "ped=crosses");
  EXPECT_EQ(TruthText({{"oncoming", "turns_left"}, {"crossing", "passes"}}),
            "crossing=passes,oncoming=turns_left");
}

TEST(TruthText, NoAgentsIsADash) { EXPECT_EQ(TruthText({}), "-"); }

}  // namespace
}  // namespace ddp::twin
