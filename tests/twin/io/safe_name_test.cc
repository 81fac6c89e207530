// Names from input are data (twin/io/safe_name.h): the safe set, and a file name joined to its
// folder only when it stays inside it.

#include "twin/io/safe_name.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace ddp::twin {
namespace {

namespace fs = std::filesystem;

TEST(SafeName, TheShippedSpellingsAreSafe) {
  for (const char* name : {"pedestrian_may_cross", "ped", "walks_on", "u6", "A.b-c_9", "7"}) {
    EXPECT_TRUE(IsSafeName(name)) << name;
  }
  EXPECT_TRUE(IsSafeName(std::string(kMaxNameLength, 'a')));
}

TEST(SafeName, CodePathsAndOptionsAreNot) {
  for (const char* name : {"", "a';touch X;'b", "g\"; x=system(\"touch X\"); y=\"", "../../ESCAPED",
                           "..", ".", ".hidden", "-rf", "a/b", "a b", "a`b`", "a$b", "a@b", "a\nb",
                           "a\\b", "\xc3\xa9t\xc3\xa9"}) {
    EXPECT_FALSE(IsSafeName(name)) << name;
  }
  EXPECT_FALSE(IsSafeName(std::string(kMaxNameLength + 1, 'a')));
  EXPECT_FALSE(IsSafeName(std::string("a\0b", 3)));
}

TEST(PathInside, JoinsOneComponent) {
  EXPECT_EQ(PathInside("out/plots", "x__speed.png"), fs::path("out/plots/x__speed.png"));
  // dots inside a name are fine: only "." and ".." name a folder
  EXPECT_EQ(PathInside("m", "a..b.mp4"), fs::path("m/a..b.mp4"));
  EXPECT_EQ(PathInside("m", "it's `x`.gp"), fs::path("m/it's `x`.gp"));
}

TEST(PathInside, RefusesWhatWouldLeaveTheFolder) {
  for (const char* name : {"", ".", "..", "../../ESCAPED__x.mp4", "a/b.png", "/etc/passwd"}) {
    EXPECT_THROW(PathInside("media", name), std::invalid_argument) << name;
  }
  EXPECT_THROW(PathInside("media", std::string("a\0b", 3)), std::invalid_argument);
  try {
    PathInside("media", "../x.png");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "'../x.png' is not a file name inside media");
  }
}

}  // namespace
}  // namespace ddp::twin
