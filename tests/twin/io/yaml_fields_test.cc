#include "twin/io/yaml_fields.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

namespace ddp::twin {
namespace {

using ::testing::AllOf;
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

// models/car.yaml: every key has a meaning, so even one far from every known key is refused
TEST(YamlFieldsTest, CheckOnlyKeysRefusesEveryUnknownKey) {
  const Field r = Field::Parse("speed: 1\nnotes: hi\n", "f.yaml");
  EXPECT_EQ(ErrorOf([&] {
              r.CheckOnlyKeys({"speed", "goal"});
            }),
            "f.yaml: notes: unknown key 'notes' (expected one of speed, goal)");
  EXPECT_EQ(ErrorOf([&] { Field::Parse("sped: 1\n", "f.yaml").CheckOnlyKeys({"speed"}); }),
            "f.yaml: sped: unknown key 'sped' (did you mean 'speed'?)");
  EXPECT_EQ(ErrorOf([&] { Field::Parse("speed: 1\n", "f.yaml").CheckOnlyKeys({"speed"}); }), "");
}

// Issue #18: text parsed without a file name printed ": speed: ..." (an empty name)
TEST(YamlFieldsTest, AnEmptyFileLabelIsShownAsSuch) {
  EXPECT_EQ(ErrorOf([] { Field::Parse("speed: x\n", "").Get("speed").Number(); }),
            "(no name): speed: expected a finite number, got 'x'");
  EXPECT_THAT(ErrorOf([] { Field::Parse("a: [\n", ""); }), HasSubstr("(no name): line "));
  EXPECT_THAT(ErrorOf([] { ReadTextFile("", 10); }), HasSubstr("(no name): cannot read"));
}

TEST(YamlFieldsTest, SyntaxErrorsGiveLineAndColumn) {
  EXPECT_THAT(ErrorOf([] { Field::Parse("a: 1\nb: [2, 3\n", "f.yaml"); }),
              HasSubstr("f.yaml: line "));
  EXPECT_THAT(ErrorOf([] { Field::Load("/no/such/file.yaml"); }),
              HasSubstr("/no/such/file.yaml: cannot read the file"));
}

// Issue #12: what YAML accepts silently but a scenario must not mean.
TEST(YamlFieldsTest, NumbersAreDecimalOnly) {
  const Field r = Field::Parse(
      "hex: 0x10\noct: 0o10\nold_oct: 010\nbin: 0b1\nlead: 00.5\nneg_hex: -0x1\nunder: 1_000\n"
      "ok1: -1.5\nok2: .5\nok3: 3e-2\nok4: +2\nok5: 0\nok6: 0.25\nok7: 5.\nok8: -0\n",
      "f.yaml");
  for (const char* key : {"hex", "oct", "old_oct", "bin", "lead", "neg_hex"}) {
    EXPECT_THAT(ErrorOf([&] { r.Get(key).Number(); }),
                AllOf(HasSubstr(std::string("f.yaml: ") + key + ": expected a finite number"),
                      HasSubstr("decimal")))
        << key;
    EXPECT_THAT(ErrorOf([&] { r.Get(key).Integer(); }), HasSubstr("expected a whole number"));
  }
  EXPECT_THAT(ErrorOf([&] { r.Get("under").Number(); }), HasSubstr("expected a finite number"));
  EXPECT_DOUBLE_EQ(r.Get("ok1").Number(), -1.5);
  EXPECT_DOUBLE_EQ(r.Get("ok2").Number(), 0.5);
  EXPECT_DOUBLE_EQ(r.Get("ok3").Number(), 0.03);
  EXPECT_DOUBLE_EQ(r.Get("ok4").Number(), 2.0);
  EXPECT_DOUBLE_EQ(r.Get("ok5").Number(), 0.0);
  EXPECT_DOUBLE_EQ(r.Get("ok6").Number(), 0.25);
  EXPECT_DOUBLE_EQ(r.Get("ok7").Number(), 5.0);
  EXPECT_EQ(r.Get("ok8").Integer(), 0);
  EXPECT_EQ(r.Get("ok5").Integer(), 0);
  EXPECT_EQ(r.Get("ok4").Integer(), 2);
}

TEST(YamlFieldsTest, AKeyGivenTwiceIsAnError) {
  EXPECT_EQ(ErrorOf([] { Field::Parse("a: 1\nb: 2\na: 3\n", "f.yaml"); }),
            "f.yaml: a: key 'a' given twice (lines 1 and 3)");
  EXPECT_EQ(ErrorOf([] { Field::Parse("x:\n  - {p: 1, p: 2}\n", "f.yaml"); }),
            "f.yaml: x[0].p: key 'p' given twice (lines 2 and 2)");
  EXPECT_EQ(ErrorOf([] { Field::Parse("a: 1\nb: {a: 1}\n", "f.yaml"); }), "");  // other maps
}

TEST(YamlFieldsTest, ASecondDocumentIsAnError) {
  EXPECT_EQ(ErrorOf([] { Field::Parse("a: 1\n---\nb: 2\n", "f.yaml"); }),
            "f.yaml: line 2: a second YAML document; the file must hold one");
  EXPECT_EQ(ErrorOf([] { Field::Parse("---\na: 1\n...\n", "f.yaml"); }), "");  // one, marked
  EXPECT_FALSE(Field::Parse("", "f.yaml").IsMap());                            // none: null
}

TEST(YamlFieldsTest, AStrayCommaIsASyntaxError) {
  // yaml-cpp 0.7's LoadAll never returns on this (yaml_document.h); Field::Parse does not use it
  EXPECT_EQ(ErrorOf([] { Field::Parse("- a\n,\n", "f.yaml"); }),
            "f.yaml: line 2, column 1: YAML does not parse: unexpected ','");
}

TEST(YamlFieldsTest, NestingAndAliasExpansionAreBounded) {
  const std::string deep =
      std::string(kMaxYamlDepth + 1, '[') + std::string(kMaxYamlDepth + 1, ']');
  EXPECT_THAT(ErrorOf([&] { Field::Parse("a: " + deep + "\n", "f.yaml"); }),
              HasSubstr("nested deeper than 64 levels"));
  const std::string ok = std::string(kMaxYamlDepth - 1, '[') + std::string(kMaxYamlDepth - 1, ']');
  EXPECT_EQ(ErrorOf([&] { Field::Parse("a: " + ok + "\n", "f.yaml"); }), "");
  // "billion laughs": nine levels of ten aliases would be 10^9 values from 300 bytes
  std::string laughs = "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int i = 1; i <= 9; ++i) {
    const std::string p = "*l" + std::to_string(i - 1);
    laughs += "l" + std::to_string(i) + ": &l" + std::to_string(i) + " [" + p;
    for (int k = 1; k < 10; ++k) laughs += ", " + p;
    laughs += "]\n";
  }
  EXPECT_THAT(ErrorOf([&] { Field::Parse(laughs, "f.yaml"); }),
              HasSubstr("more than 1000000 values"));
}

TEST(YamlFieldsTest, MessagesStayOneLine) {
  const Field r = Field::Parse("scene: \"street\\n\"\ntab: \"a\\tb\\x01\"\n", "f.yaml");
  EXPECT_EQ(ErrorOf([&] { r.Get("scene").Fail("'" + r.Get("scene").String() + "' is odd"); }),
            "f.yaml: scene: 'street\\n' is odd");
  EXPECT_EQ(EscapeControl("a\tb\x01\r\x7f"
                          "c"),
            "a\\tb\\x01\\r\\x7fc");
  EXPECT_EQ(ErrorOf([] { Field::Parse("\"a\\nb\": 1\n\"a\\nb\": 2\n", "f.yaml"); }),
            "f.yaml: a\\nb: key 'a\\nb' given twice (lines 1 and 2)");
}

TEST(YamlFieldsTest, FilesAreReadUpToALimit) {
  const std::filesystem::path big =
      std::filesystem::temp_directory_path() / ("ddp_yaml_big_" + std::to_string(::getpid()));
  {
    std::ofstream out(big, std::ios::binary);
    out << std::string(kMaxYamlBytes + 10, 'a');
  }
  EXPECT_EQ(ErrorOf([&] { ReadTextFile(big, 1000); }), big.string() + ": larger than 1000 bytes");
  EXPECT_THAT(ErrorOf([&] { Field::Load(big); }), HasSubstr("larger than 1048576 bytes"));
  std::filesystem::remove(big);
}

// a FIFO blocked the open forever (issue 18); a directory or a device is no input either
TEST(YamlFieldsTest, InputsMustBeRegularFiles) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("ddp_yaml_kinds_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path fifo = dir / "pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(ErrorOf([&] { Field::Load(fifo); }), fifo.string() + ": not a regular file (a FIFO)");
  EXPECT_EQ(ErrorOf([&] { Field::Load(dir); }),
            dir.string() + ": not a regular file (a directory)");
  EXPECT_EQ(ErrorOf([] { ReadTextFile("/dev/zero", 1000); }),
            "/dev/zero: not a regular file (a device)");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ddp::twin
