#include "twin/yaml_fields.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <functional>
#include <string>

namespace ddp::twin {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(YamlFieldsTest, EditDistanceCountsTranspositionsOnce) {
  EXPECT_EQ(EditDistance("probability", "probability"), 0);
  EXPECT_EQ(EditDistance("porbability", "probability"), 1);
  EXPECT_EQ(EditDistance("speeed", "speed"), 1);
  EXPECT_EQ(EditDistance("sped", "speed"), 1);
  EXPECT_EQ(EditDistance("spid", "speed"), 2);
  EXPECT_EQ(EditDistance("", "abc"), 3);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3);
}

TEST(YamlFieldsTest, PathsNameNestedFieldsAndIndices) {
  const Field root = Field::Parse("a:\n  b:\n    - {c: 1}\n    - {c: x}\n", "f.yaml");
  const Field c = root.Get("a").Get("b").At(1).Get("c");
  EXPECT_EQ(c.path(), "a.b[1].c");
  EXPECT_EQ(ErrorOf([&] { c.Number(); }), "f.yaml: a.b[1].c: expected a finite number, got 'x'");
  EXPECT_EQ(ErrorOf([&] { root.Get("a").Get("z"); }), "f.yaml: a.z: missing");
  EXPECT_DOUBLE_EQ(root.Get("a").Get("b").At(0).Get("c").Number(), 1.0);
  EXPECT_FALSE(root.Find("nothing").has_value());
  EXPECT_EQ(ErrorOf([&] { root.Get("a").Number(); }), "f.yaml: a: expected a number");
  EXPECT_EQ(ErrorOf([&] { root.Get("a").Size(); }), "f.yaml: a: expected a list");
}

TEST(YamlFieldsTest, NullCountsAsMissing) {
  const Field root = Field::Parse("a: ~\nb:\n", "f.yaml");
  EXPECT_FALSE(root.Find("a").has_value());
  EXPECT_EQ(ErrorOf([&] { root.Get("b"); }), "f.yaml: b: missing");
}

TEST(YamlFieldsTest, ScalarsAreStrict) {
  const Field r = Field::Parse("n: 1e400\ni: 3.0\nb: yes\nt: true\nk: 7\ninf: .inf\n", "f.yaml");
  EXPECT_THAT(ErrorOf([&] { r.Get("n").Number(); }), HasSubstr("n: expected a finite number"));
  EXPECT_THAT(ErrorOf([&] { r.Get("inf").Number(); }), HasSubstr("inf: expected a finite"));
  EXPECT_THAT(ErrorOf([&] { r.Get("i").Integer(); }), HasSubstr("i: expected a whole number"));
  EXPECT_THAT(ErrorOf([&] { r.Get("b").Bool(); }), HasSubstr("b: expected true or false"));
  EXPECT_TRUE(r.Get("t").Bool());
  EXPECT_EQ(r.Get("k").Integer(), 7);
}

TEST(YamlFieldsTest, UnknownKeysCloseToKnownOnesAreErrors) {
  const Field r = Field::Parse("speed: 1\nsped: 2\nnotes: hi\n", "f.yaml");
  EXPECT_EQ(ErrorOf([&] {
              r.CheckKeys({"speed", "goal"});
            }),
            "f.yaml: sped: unknown key 'sped' (did you mean 'speed'?)");
  const Field ok = Field::Parse("speed: 1\nnotes: hi\n", "f.yaml");
  EXPECT_EQ(ErrorOf([&] { ok.CheckKeys({"speed", "goal"}); }), "");
  EXPECT_THAT(ErrorOf([&] { Field::Parse("- 1\n", "f.yaml").CheckKeys({"a"}); }),
              HasSubstr("expected a mapping"));
}

TEST(YamlFieldsTest, SyntaxErrorsGiveLineAndColumn) {
  EXPECT_THAT(ErrorOf([] { Field::Parse("a: 1\nb: [2, 3\n", "f.yaml"); }),
              HasSubstr("f.yaml: line "));
  EXPECT_THAT(ErrorOf([] { Field::Load("/no/such/file.yaml"); }),
              HasSubstr("/no/such/file.yaml: cannot read the file"));
}

}  // namespace
}  // namespace ddp::twin
