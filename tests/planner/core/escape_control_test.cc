// Messages built from input stay one line and cannot drive a terminal (issue #18).

#include "planner/core/escape_control.h"

#include <gtest/gtest.h>

#include <string>

namespace ddp::planner {
namespace {

TEST(EscapeControlTest, EveryControlCharacterIsWrittenAsAnEscape) {
  EXPECT_EQ(EscapeControl("plain ünïcode.yaml"), "plain ünïcode.yaml");
  EXPECT_EQ(EscapeControl("a\nb\tc\rd"), "a\\nb\\tc\\rd");
  EXPECT_EQ(EscapeControl("\033[2J\x7f"), "\\x1b[2J\\x7f");
  EXPECT_EQ(EscapeControl(std::string("a\0b", 3)), "a\\x00b");
  for (int c = 0; c < 0x20; ++c) {
    const std::string out = EscapeControl(std::string(1, static_cast<char>(c)));
    EXPECT_EQ(out[0], '\\') << c;
  }
}

TEST(EscapeControlTest, AnEmptyNameIsShownAsSuch) {
  EXPECT_EQ(ShownName(""), "(no name)");
  EXPECT_EQ(ShownName("x\n"), "x\\n");
}

}  // namespace
}  // namespace ddp::planner
